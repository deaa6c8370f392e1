#include "syncopt/commands/duty.hpp"

#include <cmath>

#include "syncopt/common/text.hpp"

namespace syncopt::commands {

std::optional<OptionsError> DutyOptions::problem() const {
  if (cycle.empty()) return OptionsError("cycle", "give the drive cycle's gear trace (a CSV with time_s, gear and vehicle_speed_kmh)");
  for (const auto& [field, value] : {std::pair{"accelerating_m_s2", rule.accelerating_m_s2}, std::pair{"decelerating_m_s2", rule.decelerating_m_s2}})
    if (!(value >= kIntentThreshold.min && value <= kIntentThreshold.max))
      return OptionsError(field, common::shortest_number(value) + " is outside the accepted range [" + common::shortest_number(kIntentThreshold.min) +
                                     ", " + common::shortest_number(kIntentThreshold.max) + "] " + kIntentThreshold.unit);
  return std::nullopt;
}

bool DutyOptions::IsValid(std::string* why) const { return is_valid(problem(), why); }

DutyResult duty(const cases::CaseSet& set, const DutyOptions& options, const RunControl& run) {
  if (const std::optional<OptionsError> p = options.problem()) throw *p;
  const model::Transmission& t = set.gears.front().transmission; // every gear's case holds the same
  std::vector<int> shafts;
  for (double s : t.gear_shaft) shafts.push_back(static_cast<int>(s));
  DutyResult out;
  out.source = set.source;
  out.cycle = options.cycle.string();
  out.rule = options.rule;
  const duty::GearTrace trace = duty::read_gear_trace(options.cycle, static_cast<int>(shafts.size()));
  if (run.cancel) run.cancel->throw_if_cancelled();
  for (const std::string& c : trace.ignored_columns)
    out.notes.push_back(trace.source + ": column '" + c + "' is no column of a gear trace; ignored");
  out.count = duty::count_engagements(trace, shafts, options.rule);
  const double km = out.distance_km();
  for (std::size_t i = 0; i < shafts.size(); ++i) {
    GearDuty g;
    g.gear = static_cast<int>(i) + 1;
    g.shaft = shafts[i];
    for (const duty::SynchroniserEngagement& e : out.count.engagements) {
      if (e.gear != g.gear) continue;
      (e.direction == duty::Direction::Up ? g.up : g.down) += 1;
      (e.trigger == duty::Trigger::Preselection ? g.preselections : g.shifts) += 1;
    }
    g.up_per_km = km > 0 ? g.up / km : 0;
    g.down_per_km = km > 0 ? g.down / km : 0;
    out.gears.push_back(g);
  }
  return out;
}

} // namespace syncopt::commands
