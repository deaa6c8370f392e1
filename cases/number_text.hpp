#pragma once
// Numbers typed as text: command-line options and the Python module's arguments. CLI11's Range compares with < and >, which NaN passes, and
// its delimiter drops empty list elements; every numeric option goes through these instead.
// Each returns an error message naming the option, the text and the accepted range ("" if fine).

#include <cstdint>
#include <string>
#include <vector>

namespace syncopt::cases {

struct NumberRule {
  double min;
  double max;
  const char* unit; ///< "" for none
};

/// Oil temperatures a study may ask for (`--oil-temp`, the Python module's oil_temps_c).
inline constexpr NumberRule kOilTemperatures{-50.0, 150.0, "degC"};
/// A tooth alignment psi_0 (`simulate --alignment`, the Python module's alignment_rad): a
/// little over one turn either way.
inline constexpr NumberRule kAlignment{-6.3, 6.3, "rad"};
/// Engine speeds of a drag map (`dragmap --speeds`, the Python module's speeds).
inline constexpr int kMinMapSpeeds = 2, kMaxMapSpeeds = 1000;
/// Elements of any comma-separated option list at most (sweep --values as --steps, --oil-temp).
inline constexpr std::size_t kMaxListElements = 1000;

/// A finite number in [min, max], the whole text consumed (no "7abc", no "nan", no "inf").
std::string check_number(const std::string& option, const std::string& text, const NumberRule& rule, double* out = nullptr);

/// A whole number in [min, max], digits only (no sign, no "1e3", no "nan"): CLI11 reads "-1"
/// into an unsigned option as 2^64 - 1 and an empty text as 0.
std::string check_whole_number(const std::string& option, const std::string& text, std::uint64_t min, std::uint64_t max,
                               std::uint64_t* out = nullptr);

/// The elements of a comma-separated list, none of them empty.
std::string split_list(const std::string& option, const std::string& text, std::vector<std::string>* out);

/// A comma-separated list of such numbers, none empty.
std::string check_number_list(const std::string& option, const std::string& text, const NumberRule& rule,
                              std::vector<double>* out = nullptr);

} // namespace syncopt::cases
