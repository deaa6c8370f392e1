#include "syncopt/commands/simulate.hpp"

#include "syncopt/commands/option_rules.hpp"
#include "syncopt/model/drag_torque.hpp"

namespace syncopt::commands {

std::optional<OptionsError> SimulateOptions::problem() const { return alignment_problem("alignment_rad", alignment_rad); }

bool SimulateOptions::IsValid(std::string* why) const { return is_valid(problem(), why); }

SimulateResult simulate(const cases::CaseSet& set, const SimulateOptions& options, const RunControl& run) {
  if (const std::optional<OptionsError> p = options.problem()) throw *p;
  if (run.cancel) run.cancel->throw_if_cancelled();
  SimulateResult out;
  out.source = set.source;
  out.gear = &set.gear(options.gear.value_or(set.default_gear));
  const auto drag = model::make_shift_drag(*out.gear);
  model::SimulationOptions sim;
  sim.record_trace = options.record_trace;
  out.result = model::EngagementSimulator(*out.gear, *drag, sim).simulate(options.alignment_rad);
  return out;
}

} // namespace syncopt::commands
