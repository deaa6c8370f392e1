#pragma once
// A trace measured on a rig: a CSV with `time_s` and any of the channels syncopt's own trace.csv
// writes, in the same names and SI units. Read and checked here; a bad file is a CaseError naming
// the file, line and column (the CLI's exit 2), so nothing is fitted to it.

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "syncopt/model/engagement.hpp"

namespace syncopt::calibration {

/// The channels a rig records that the model simulates.
enum class Channel { SleevePosition, P1, P2, GearSpeed, Slip, SleeveForce };
inline constexpr int kChannelCount = 6;
constexpr std::array<std::string_view, kChannelCount> enum_names(Channel) {
  return {"sleeve_position_m", "p1_pa", "p2_pa", "gear_speed_rad_s", "slip_rad_s", "sleeve_force_n"};
}

/// What a channel may physically hold, in SI, and the unit slip a value outside it suggests.
struct ChannelSpec {
  Channel channel;
  std::string_view unit;
  double min, max;
  std::string_view slip_hint; ///< "millimetres where metres are expected (multiply by 1e-3)"
  double (*simulated)(const model::TraceSample&);
};
const ChannelSpec& spec_of(Channel c);

inline constexpr std::size_t kMinSamples = 20;
inline constexpr std::size_t kMaxSamples = 100000;

struct MeasuredTrace {
  std::string source;        ///< the file as given
  std::vector<double> time_s;
  /// One column per channel the file has (NaN-free, same length as time_s).
  std::vector<std::pair<Channel, std::vector<double>>> channels;
  std::vector<std::string> ignored_columns; ///< columns that are no channel of the model
  const std::vector<double>* column(Channel c) const;
};

/// Reads and checks a trace: a header with `time_s`, at least kMinSamples rows, time strictly
/// increasing, every value a finite number inside its channel's physical range. Throws
/// cases::CaseError on the first problem found.
MeasuredTrace read_measured_trace(const std::filesystem::path& path);
MeasuredTrace parse_measured_trace(std::string_view text, const std::string& source);

} // namespace syncopt::calibration
