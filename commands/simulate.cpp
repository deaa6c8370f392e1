#include "commands/simulate.hpp"

#include "cases/number_text.hpp"
#include "common/text.hpp"
#include "model/drag_torque.hpp"

namespace syncopt::commands {

std::optional<OptionsError> SimulateOptions::problem() const {
  if (!alignment_rad) return std::nullopt;
  if (std::string why = cases::check_number("", common::shortest_number(*alignment_rad), cases::kAlignment, nullptr); !why.empty())
    return OptionsError("alignment_rad", why);
  return std::nullopt;
}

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
