#pragma once
// A drive cycle as a gear trace: the gear engaged over time with the vehicle's speed, and where
// the logger has them, the engine speed and the oil temperature. A CSV with a header naming its
// columns with their units (`time_s`, `gear`, `vehicle_speed_kmh`, optional `engine_speed_rpm`,
// `oil_temp_c`); converted to SI here. A bad file is a CaseError naming its line and column.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace syncopt::duty {

inline constexpr std::size_t kMinTraceSamples = 2;
/// A day of driving at 10 Hz: a bound on the file's memory, not on any real cycle (WLTC: 1,800 s at 1 Hz).
inline constexpr std::size_t kMaxTraceSamples = 1'000'000;
/// Plausible ranges that catch a unit slip: a road vehicle below 400 km/h, an engine below 20,000 rpm.
inline constexpr double kMaxVehicleSpeedKmh = 400, kMaxEngineSpeedRpm = 20000;
inline constexpr double kMinOilTempC = -40, kMaxOilTempC = 150;

struct GearTrace {
  std::string source;
  std::vector<double> time_s;             ///< strictly increasing
  std::vector<int> gear;                  ///< 0: neutral; else 1..gear count
  std::vector<double> vehicle_speed_m_s;  ///< >= 0
  std::optional<std::vector<double>> engine_speed_rad_s;
  std::optional<std::vector<double>> oil_temperature_k;
  std::vector<std::string> ignored_columns;
};

/// `gear_count`: the transmission's gears (a gear above it is refused with the line).
GearTrace parse_gear_trace(std::string_view text, const std::string& source, int gear_count);
GearTrace read_gear_trace(const std::filesystem::path& path, int gear_count);

} // namespace syncopt::duty
