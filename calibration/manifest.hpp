#pragma once
// The calibration manifest (TOML): the measured traces of one synchroniser, each with its
// operating point as case overrides, its time offset, channel weights and noise, and the
// tolerances `validate` judges against. Paths are relative to the manifest.

#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "syncopt/calibration/measured_trace.hpp"

namespace syncopt::calibration {

/// Bounds on one fit's size (its Jacobian is residuals x values doubles).
inline constexpr std::size_t kMaxTraces = 64;

struct TraceEntry {
  std::filesystem::path file;
  std::string location;               ///< "manifest.toml:12:1", the [[trace]] table
  std::optional<int> gear;            ///< nothing: the case's default gear
  std::vector<std::string> overrides; ///< "key=value", as --set
  double time_offset_s = 0;           ///< the solenoid command on the rig's clock (the start, when fitted)
  bool fit_time_offset = false;
  std::optional<double> end_s;        ///< samples after it (rig's clock) are left out
  std::map<Channel, double> weights;  ///< default 1
  std::map<Channel, double> noise_sd; ///< standard deviation in the channel's unit; not given: estimated
  std::map<Channel, double> rms_tolerance;  ///< validate: the RMS error accepted
  std::optional<double> phase_tolerance_s;  ///< validate: the phase-end difference accepted
};

struct Manifest {
  std::string source;
  std::vector<TraceEntry> traces;
};

/// Reads a manifest; throws cases::CaseError naming file, line, key and the accepted values.
Manifest read_manifest(const std::filesystem::path& path);

} // namespace syncopt::calibration
