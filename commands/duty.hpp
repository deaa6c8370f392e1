#pragma once
// `duty`: a drive cycle's synchroniser engagements per gear and direction, in total and per km,
// from its gear trace under the DCT's preselection rule (docs/model.md section 13).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/cases/number_text.hpp"
#include "syncopt/commands/run_control.hpp"
#include "syncopt/duty/gear_trace.hpp"
#include "syncopt/duty/preselection.hpp"

namespace syncopt::commands {

/// The accepted thresholds of the rule's intent, m/s^2: above the noise of a 1 Hz trace's speed
/// (0.1 km/h per s is 0.028 m/s^2), below any real launch.
inline constexpr cases::NumberRule kIntentThreshold{0.01, 2.0, "m/s^2"};

struct DutyOptions {
  std::filesystem::path cycle;     ///< the gear trace (duty/gear_trace.hpp)
  duty::PreselectionRule rule;     ///< thresholds each in kIntentThreshold

  std::optional<OptionsError> problem() const;
  bool IsValid(std::string* why) const;
};

/// One gear's engagements over the cycle.
struct GearDuty {
  int gear = 0;
  int shaft = 0;                 ///< its input shaft (transmission.gear_shaft)
  int up = 0, down = 0;          ///< engagements into it from a lower gear (or neutral), from a higher one
  int preselections = 0, shifts = 0; ///< of those, by what asked for them
  double up_per_km = 0, down_per_km = 0;
};

struct DutyResult {
  std::string source;            ///< the case
  std::string cycle;             ///< the gear trace as given
  duty::PreselectionRule rule;
  duty::EngagementCount count;
  std::vector<GearDuty> gears;   ///< every gear of the transmission, in order
  std::vector<std::string> notes;///< columns of the trace that were ignored, said once each
  double distance_km() const { return count.distance_m / 1000; }
  int total() const { return static_cast<int>(count.engagements.size()); }
};

/// Reads the cycle (cases::CaseError for a bad file) and counts its engagements for the case's
/// transmission. Throws OptionsError for options outside their ranges.
DutyResult duty(const cases::CaseSet& set, const DutyOptions& options, const RunControl& run = {});

} // namespace syncopt::commands
