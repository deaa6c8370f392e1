#include "syncopt/commands/sensitivity.hpp"

#include <cmath>
#include <mutex>

#include "syncopt/commands/gears.hpp"
#include "syncopt/commands/option_rules.hpp"
#include "syncopt/common/text.hpp"
#include "syncopt/design/gear_optimum.hpp"
#include "syncopt/parallel/work_pool.hpp"

namespace syncopt::commands {

std::optional<OptionsError> SensitivityOptions::problem() const {
  if (auto p = alignments_problem(alignments)) return p;
  if (!(relative_step >= 1e-6 && relative_step <= 0.05))
    return OptionsError("relative_step", common::shortest_number(relative_step) + " is outside [1e-06, 0.05]");
  return std::nullopt;
}

bool SensitivityOptions::IsValid(std::string* why) const { return is_valid(problem(), why); }

SensitivityResult sensitivity(const cases::CaseSet& set, const SensitivityOptions& options, const RunControl& run) {
  if (const std::optional<OptionsError> p = options.problem()) throw *p;
  const std::vector<const model::Case*> gears = gears_of(set, options.gear);
  SensitivityResult out{set.source, options, std::vector<design::GearSensitivity>(gears.size())};
  std::mutex lock;
  std::size_t done = 0;
  if (run.progress) run.progress(0, gears.size(), "");
  parallel::run_parallel(gears.size(), run.threads, [&](std::size_t i) {
    if (run.cancel) run.cancel->throw_if_cancelled();
    out.gears[i] = design::sensitivity(*gears[i], options.objective, options.alignments, options.relative_step);
    if (run.progress) {
      std::lock_guard<std::mutex> hold(lock);
      run.progress(++done, gears.size(),
                   "gear " + std::to_string(gears[i]->gear.number) + " done (" + std::to_string(out.gears[i].parameters.size()) + " parameters)");
    }
  });
  return out;
}

} // namespace syncopt::commands
