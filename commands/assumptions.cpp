#include "syncopt/commands/assumptions.hpp"

#include <cmath>

#include "syncopt/cases/assumptions.hpp"
#include "syncopt/commands/gears.hpp"
#include "syncopt/commands/option_rules.hpp"
#include "syncopt/common/text.hpp"
#include "syncopt/design/gear_optimum.hpp"

namespace syncopt::commands {

std::optional<OptionsError> AssumptionsOptions::problem() const {
  if (!(range_pct >= kMinRangePct && range_pct <= kMaxRangePct))
    return OptionsError("range_pct", common::shortest_number(range_pct) + " is outside [" + common::shortest_number(kMinRangePct) + ", " +
                                         common::shortest_number(kMaxRangePct) + "] %");
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    const design::AssumptionRange& r = ranges[i];
    if (!std::isfinite(r.low) || !std::isfinite(r.high))
      return OptionsError("ranges", "range " + std::to_string(i + 1) + " (" + r.key + "): give two finite numbers in the key's file unit");
  }
  if (auto p = alignments_problem(alignments)) return p;
  return std::nullopt;
}

bool AssumptionsOptions::IsValid(std::string* why) const { return is_valid(problem(), why); }

AssumptionsResult assumptions(const cases::CaseSource& source, const std::vector<std::string>& sets, const std::string& case_path,
                              const AssumptionsOptions& options, const RunControl& run) {
  if (const std::optional<OptionsError> p = options.problem()) throw *p;
  const cases::CaseSet set = source.resolve(sets);
  design::ScreenOptions screen;
  screen.relative_range = options.range_pct / 100.0;
  screen.ranges = options.ranges;
  screen.alignments = options.alignments;
  screen.threads = run.threads;
  screen.cancel = run.cancel;
  for (const model::Case* g : gears_of(set, options.gear)) screen.gears.push_back(g->gear.number);
  if (run.progress) screen.progress = [&run](std::size_t done, std::size_t total) { run.progress(done, total, ""); };
  return {set.source, screen.relative_range, design::screen_assumptions(source, sets, cases::assumed_values_of_file(case_path), screen)};
}

} // namespace syncopt::commands
