#include "syncopt/commands/prices.hpp"

#include "syncopt/commands/gears.hpp"
#include "syncopt/commands/option_rules.hpp"
#include "syncopt/design/gear_optimum.hpp"
#include "syncopt/parallel/work_pool.hpp"

namespace syncopt::commands {

std::optional<OptionsError> PricesOptions::problem() const {
  if (objective == design::Objective::Worst) return OptionsError("objective", "worst is not priced; accepted: design, mean");
  if (auto p = alignments_problem(alignments)) return p;
  if (auto p = evaluations_problem(max_evaluations)) return p;
  return std::nullopt;
}

bool PricesOptions::IsValid(std::string* why) const { return is_valid(problem(), why); }

PricesResult prices(const cases::CaseSet& set, const PricesOptions& options, const RunControl& run) {
  if (const std::optional<OptionsError> p = options.problem()) throw *p;
  const std::vector<const model::Case*> gears = gears_of(set, options.gear);
  design::PriceOptions po;
  po.alignments = options.alignments;
  po.max_evaluations = options.max_evaluations;
  po.threads = run.threads > 0 ? run.threads : parallel::default_threads(); // the solves count threads, not 0 for all
  PricesResult out{set.source, options.objective, {}};
  if (run.progress) run.progress(0, gears.size(), "");
  for (const model::Case* g : gears) {
    if (run.cancel) run.cancel->throw_if_cancelled();
    out.gears.push_back(design::gear_prices(*g, options.objective, po));
    if (run.progress) run.progress(out.gears.size(), gears.size(), "gear " + std::to_string(g->gear.number) + " done");
  }
  return out;
}

} // namespace syncopt::commands
