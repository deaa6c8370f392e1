#include "syncopt/commands/check.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>

#include "syncopt/common/text.hpp"
#include "syncopt/model/design_variables.hpp"

#include "syncopt/commands/gears.hpp"
#include "syncopt/commands/option_rules.hpp"
#include "syncopt/model/oil.hpp"
#include "syncopt/parallel/work_pool.hpp"

namespace syncopt::commands {

std::optional<OptionsError> CheckOptions::problem() const {
  if (auto p = oil_temperatures_problem("oil_temps_c", oil_temps_c)) return p;
  if (!(std::isfinite(fix_margin_pct) && fix_margin_pct >= 0 && fix_margin_pct <= kMaxFixMarginPct))
    return OptionsError("fix_margin_pct", common::readable_number(fix_margin_pct) + " is outside [0, " + common::readable_number(kMaxFixMarginPct) + "] %");
  for (std::size_t i = 0; i < tolerances.size(); ++i) {
    const FixTolerance& t = tolerances[i];
    const auto& all = model::design_variables();
    const auto v = std::find_if(all.begin(), all.end(), [&](const model::DesignVariableInfo& d) { return d.case_key == t.key; });
    if (v == all.end()) {
      std::vector<std::string> keys;
      for (const model::DesignVariableInfo& d : all) keys.emplace_back(d.case_key);
      return OptionsError("tolerances", "'" + t.key + "' is not a design variable; give one of " + common::quoted_list(keys));
    }
    if (!(std::isfinite(t.plus_minus) && t.plus_minus > 0))
      return OptionsError("tolerances", t.key + ": give a finite tolerance above 0 " + std::string(v->unit) + ", not " + common::readable_number(t.plus_minus));
    for (std::size_t j = 0; j < i; ++j)
      if (tolerances[j].key == t.key) return OptionsError("tolerances", t.key + " is given twice");
  }
  return std::nullopt;
}

design::FixRequirements CheckOptions::fix_requirements(const model::Case& gear) const {
  design::FixRequirements out;
  out.margin = fix_margin_pct / 100;
  for (const FixTolerance& t : tolerances) {
    const auto& all = model::design_variables();
    const auto v = std::find_if(all.begin(), all.end(), [&](const model::DesignVariableInfo& d) { return d.case_key == t.key; });
    const double span = (gear.bounds.max(v->id) - gear.bounds.min(v->id)) / v->si_per_unit;
    if (!(2 * t.plus_minus < span))
      throw OptionsError("tolerances", t.key + " +-" + common::shortest_number(t.plus_minus) + " " + std::string(v->unit) + " leaves gear " +
                                           std::to_string(gear.gear.number) + " no design: its bounds span " + common::readable_number(span) + " " +
                                           std::string(v->unit) + "; give less than half of that");
    out.tolerances.push_back({model::index_of(v->id), t.plus_minus});
  }
  return out;
}

bool CheckOptions::IsValid(std::string* why) const { return is_valid(problem(), why); }

std::vector<const model::Case*> CheckResult::scoped_gears() const {
  std::vector<const model::Case*> out;
  for (const CheckedGear& g : gears) out.push_back(&g.scoped);
  return out;
}

std::vector<constraints::GearAssessment> CheckResult::assessments() const {
  std::vector<constraints::GearAssessment> out;
  for (const CheckedGear& g : gears) out.push_back(g.assessment);
  return out;
}

std::vector<std::vector<design::DesignFix>> CheckResult::all_fixes() const {
  std::vector<std::vector<design::DesignFix>> out;
  for (const CheckedGear& g : gears) out.push_back(g.fixes);
  return out;
}

CheckResult check(const cases::CaseSet& set, const CheckOptions& options, const RunControl& run) {
  if (const std::optional<OptionsError> p = options.problem()) throw *p;
  std::vector<double> temps_k;
  for (double t : options.oil_temps_c) temps_k.push_back(t + model::kCelsiusToKelvin);
  CheckResult out;
  out.source = set.source;
  out.several_gears = set.gears.size() > 1;
  // Every gear over the run's temperatures, once: the verdict, its fixes and the report's
  // windows and sensitivities all judge these cases (issue 36 item 1).
  for (const model::Case* c : gears_of(set, options.gear)) out.gears.push_back({constraints::over_drag_map_temperatures(*c, temps_k), {}, {}, {}, set.address_of(c->gear.number)});
  const std::size_t n = out.gears.size();
  std::vector<design::FixRequirements> asked; // before any work: a tolerance too wide for a gear's bounds is a usage error
  for (const CheckedGear& g : out.gears) asked.push_back(options.fix_requirements(g.scoped));
  std::mutex lock;
  std::size_t done = 0;
  if (run.progress) run.progress(0, n, "");
  parallel::run_parallel(n, run.threads, [&](std::size_t i) {
    if (run.cancel) run.cancel->throw_if_cancelled();
    out.gears[i].assessment = constraints::assess_gear(out.gears[i].scoped);
    if (run.progress) {
      std::lock_guard<std::mutex> hold(lock);
      run.progress(++done, n, "gear " + std::to_string(out.gears[i].scoped.gear.number) + " done");
    }
  });
  // The smallest fix of each failing gear, by optimisation (design/nearest_fix.hpp); one thread
  // per gear: the gears are the pool's items.
  parallel::run_parallel(n, run.threads, [&](std::size_t i) {
    CheckedGear& g = out.gears[i];
    if (g.assessment.feasible) return;
    if (run.cancel) run.cancel->throw_if_cancelled();
    if (run.say) {
      std::lock_guard<std::mutex> hold(lock);
      run.say("gear " + std::to_string(g.scoped.gear.number) + " fails; searching its smallest fix...");
    }
    g.fixes = design::check_fixes(g.scoped, {}, asked[i]);
    // No geometry carries the drag (the closed forms prove it): what the drag model's own knobs give.
    if (!design::violated_over_bounds(g.scoped, g.assessment.map).empty()) g.knobs = design::drag_knob_table(g.scoped, g.assessment);
  });
  for (const CheckedGear& g : out.gears) out.feasible = out.feasible && g.assessment.feasible;
  return out;
}

} // namespace syncopt::commands
