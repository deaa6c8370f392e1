#include "syncopt/design/nearest_fix.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>

#include "syncopt/common/text.hpp"
#include "syncopt/constraints/closed_form.hpp"
#include "syncopt/constraints/registry.hpp"
#include "syncopt/model/design_variables.hpp"
#include "syncopt/model/drag_map.hpp"

namespace syncopt::design {
namespace {

// The design problem over the variables in `free` (the others held at the case's values), with
// the squared scaled distance from the case's design as its objective or the base's own. Asked
// for tolerances, each condition is its least over the design and the tolerances' corners (a
// corner's least margin is smooth where one corner stays the worst), and a toleranced variable's
// bounds close in by its tolerance so that every corner lies inside them.
class RestrictedProblem final : public optim::Problem {
 public:
  RestrictedProblem(SynchroniserProblem& base, std::vector<std::size_t> free, bool nearest, std::vector<double> from,
                    const FixRequirements& asked)
      : base_(base), free_(std::move(free)), x0_(base.start()), from_(std::move(from)), nearest_(nearest), asked_(asked) {
    for (const optim::Variable& v : base_.variables()) span_.push_back(v.upper - v.lower);
  }
  std::vector<optim::Variable> variables() const override {
    const std::vector<optim::Variable> all = toleranced_variables(base_, asked_);
    std::vector<optim::Variable> out;
    for (std::size_t i : free_) {
      out.push_back(all[i]);
      if (!from_.empty()) out.back().start = from_[i]; // another start than the case's design
      out.back().start = std::clamp(out.back().start, out.back().lower, out.back().upper);
    }
    return out;
  }
  std::vector<std::string> constraint_names() const override { return base_.constraint_names(); }
  std::vector<double> full(const std::vector<double>& x) const {
    std::vector<double> out = x0_;
    for (std::size_t k = 0; k < free_.size(); ++k) out[free_[k]] = x[k];
    return out;
  }
  optim::PointValues evaluate(const std::vector<double>& x) override {
    const std::vector<double> at = full(x);
    optim::PointValues v = base_.evaluate(at);
    for (const std::vector<double>& corner : asked_.corners(at)) {
      const optim::PointValues c = base_.evaluate(corner);
      for (std::size_t i = 0; i < v.constraints.size() && i < c.constraints.size(); ++i) v.constraints[i] = std::min(v.constraints[i], c.constraints[i]);
      v.ok = v.ok && c.ok;
    }
    if (!nearest_) return v;
    v.objective = 0;
    for (std::size_t k = 0; k < free_.size(); ++k) v.objective += std::pow((at[free_[k]] - x0_[free_[k]]) / span_[free_[k]], 2);
    return v;
  }
  bool concurrent_evaluation() const override { return base_.concurrent_evaluation(); }

  // The base's variables with each toleranced one's bounds closed in by its tolerance.
  static std::vector<optim::Variable> toleranced_variables(const SynchroniserProblem& base, const FixRequirements& asked) {
    std::vector<optim::Variable> all = base.variables();
    for (const DrawingTolerance& t : asked.tolerances) {
      all.at(t.variable).lower += t.plus_minus;
      all.at(t.variable).upper -= t.plus_minus;
    }
    return all;
  }

 private:
  SynchroniserProblem& base_;
  std::vector<std::size_t> free_;
  std::vector<double> x0_, from_, span_;
  bool nearest_;
  const FixRequirements& asked_;
};

} // namespace

std::vector<std::vector<double>> FixRequirements::corners(const std::vector<double>& x) const {
  std::vector<std::vector<double>> out;
  if (tolerances.empty()) return out;
  const std::size_t n = std::size_t{1} << tolerances.size();
  for (std::size_t k = 0; k < n; ++k) {
    std::vector<double> corner = x;
    for (std::size_t t = 0; t < tolerances.size(); ++t)
      corner.at(tolerances[t].variable) += ((k >> t) & 1U ? 1.0 : -1.0) * tolerances[t].plus_minus;
    out.push_back(std::move(corner));
  }
  return out;
}

std::string FixRequirements::corner_name(std::size_t k) const {
  std::string out;
  for (std::size_t t = 0; t < tolerances.size(); ++t) {
    const model::DesignVariableInfo& v = model::design_variables().at(tolerances[t].variable);
    out += (out.empty() ? "" : ", ") + std::string(v.case_key) + ((k >> t) & 1U ? " +" : " -") +
           common::shortest_number(tolerances[t].plus_minus) + " " + std::string(v.unit);
  }
  return out;
}

constraints::ConstraintResult smallest_condition(const constraints::GearAssessment& a) {
  constraints::ConstraintResult smallest;
  bool any = false;
  for (const constraints::ConstraintResult& r : constraints::optimiser_conditions({a.design, a.map, a.shifts}))
    if (!any || r.margin < smallest.margin) {
      smallest = r;
      any = true;
    }
  return smallest;
}

std::vector<double> solve_over(SynchroniserProblem& base, const std::vector<std::size_t>& free, bool nearest,
                               const optim::SolverOptions& options, optim::SolveResult* result, const std::vector<double>& from,
                               const FixRequirements& asked) {
  base.require_margin(asked.margin);
  RestrictedProblem problem(base, free, nearest, from, asked);
  optim::SolveResult r = optim::solve(problem, options);
  std::vector<double> x = problem.full(r.x);
  if (result) *result = std::move(r);
  return x;
}

double scaled_distance(const SynchroniserProblem& problem, const std::vector<double>& x) {
  const std::vector<optim::Variable> v = problem.variables();
  const std::vector<double> x0 = problem.start();
  double sum = 0;
  for (std::size_t i = 0; i < static_cast<std::size_t>(kGeometryVariables); ++i)
    sum += std::pow((x[i] - x0[i]) / (v[i].upper - v[i].lower), 2);
  return std::sqrt(sum);
}

namespace {

enum class Rounding { AwayFromCase, Nearest, TowardCase };

// x on the manufacturing grid as a drawing states it: a move below half a step is no move; a
// larger one rounds away from the case's value (deeper into the feasible side of the boundary a
// nearest search stopped on), to the nearest grid point, or toward the case's value, inside the
// bounds.
std::vector<double> on_grid(const SynchroniserProblem& base, std::vector<double> x, Rounding mode, const FixRequirements& asked) {
  const std::vector<optim::Variable> variables = RestrictedProblem::toleranced_variables(base, asked);
  const std::vector<double> x_case = base.start();
  for (std::size_t i = 0; i < static_cast<std::size_t>(kGeometryVariables); ++i) {
    const double step = model::design_variables()[i].manufacturing_step, dx = x[i] - x_case[i];
    if (std::abs(dx) < step / 2) {
      x[i] = x_case[i];
      continue;
    }
    const double steps = x[i] / step;
    const bool up = mode == Rounding::AwayFromCase ? dx > 0 : dx < 0;
    const double grid = mode == Rounding::Nearest ? std::round(steps) : up ? std::ceil(steps - 1e-9) : std::floor(steps + 1e-9);
    x[i] = std::clamp(std::round(grid * step * 1e9) / 1e9, variables[i].lower, variables[i].upper);
  }
  return x;
}

// A fix held to `asked`: its design and every corner of the tolerances re-checked; feasible where
// each is and every condition keeps asked.margin; the smallest condition and where it lies kept.
void judge(DesignFix& f, const FixRequirements& asked, const SynchroniserProblem& base) {
  f.asked = asked;
  f.ends.clear();
  f.smallest = smallest_condition(f.recheck);
  f.smallest_at = "the design";
  const std::vector<std::vector<double>> corners = asked.corners(f.x);
  for (std::size_t k = 0; k < corners.size(); ++k) {
    ToleranceEnd end{corners[k], base.evaluator().recheck(base.evaluator().evaluate(base.design(corners[k])))};
    const constraints::ConstraintResult least = smallest_condition(end.recheck);
    if (least.margin < f.smallest->margin) {
      f.smallest = least;
      f.smallest_at = asked.corner_name(k);
    }
    f.feasible = f.feasible && end.recheck.feasible;
    f.ends.push_back(std::move(end));
  }
  f.feasible = f.feasible && f.smallest->margin >= asked.margin;
}

} // namespace

std::vector<DesignFix> smallest_fixes(const model::Case& c, int alignments, const optim::SolverOptions& options,
                                      const FixRequirements& asked) {
  SynchroniserProblem base(c, c.cone.count, Objective::Design, alignments);
  const std::vector<optim::Variable> variables = base.variables();
  const std::vector<double> x_case = base.start();
  std::vector<std::size_t> all;
  for (std::size_t i = 0; i < static_cast<std::size_t>(kGeometryVariables); ++i) all.push_back(i);
  std::vector<DesignFix> out;
  // No search where the closed forms prove that no design in the bounds can pass.
  if (!violated_over_bounds(c, base.evaluator().drag_map()).empty()) return out;

  // A candidate on the grid, re-checked as `check` checks; where the optimiser's answer was
  // feasible but its rounding is not, the other roundings are tried. Nothing for a no-op. The
  // pointer returned is into `out`: valid until the next candidate is added. A design already
  // listed is not added again (its listing is returned).
  auto add = [&](const std::vector<std::size_t>& free, const std::vector<double>& x, const optim::SolveResult& r) -> const DesignFix* {
    std::optional<DesignFix> first;
    for (Rounding mode : {Rounding::AwayFromCase, Rounding::Nearest, Rounding::TowardCase}) {
      DesignFix f;
      for (std::size_t i : free) f.free.push_back(variables[i].name);
      f.x = on_grid(base, x, mode, asked);
      f.status = r.status;
      f.evaluations = r.evaluations;
      f.distance = scaled_distance(base, f.x);
      for (std::size_t i = 0; i < static_cast<std::size_t>(kGeometryVariables); ++i)
        if (f.x[i] != x_case[i])
          f.changes.push_back({std::string(model::design_variables()[i].case_key), variables[i].unit, x_case[i], f.x[i]});
      if (f.changes.empty()) continue; // never a no-op
      f.recheck = base.evaluator().recheck(base.evaluator().evaluate(base.design(f.x)));
      f.feasible = f.recheck.feasible;
      if (asked.any()) judge(f, asked, base);
      const bool done = f.feasible || !r.feasible;
      if (!first || f.feasible) first = std::move(f);
      if (done) break;
    }
    if (!first) return nullptr;
    // One design is one fix: the search over all variables may move only the one a single-
    // variable search moves, and the same fix printed twice reads as two.
    for (const DesignFix& listed : out)
      if (listed.x == first->x) return &listed;
    out.push_back(std::move(*first));
    return &out.back();
  };
  auto any_feasible = [&] { return std::any_of(out.begin(), out.end(), [](const DesignFix& f) { return f.feasible; }); };

  // 1. All variables together, from the case's design.
  optim::SolveResult r;
  add(all, solve_over(base, all, true, options, &r, {}, asked), r);
  // 2. Where that finds nothing feasible (a design that fails only by its alignment band, or
  // whose design shift does not engage, gives the nearest search nothing to follow: its margins
  // do not see the band), another start: the fastest feasible design a time-minimising search
  // finds (Ipopt, as `prices`; else COBYLA from seeded starts), the nearest search from there,
  // and the nearest re-checked point on the segment from the case's design to it (bisection).
  if (!any_feasible()) {
    optim::SolverOptions fastest = options;
    fastest.backend = optim::Backend::Ipopt;
    optim::SolveResult found;
    std::vector<double> x_fast = solve_over(base, all, false, fastest, &found, {}, asked);
    if (!found.feasible) {
      fastest.backend = optim::Backend::NLopt;
      fastest.starts = std::max(options.starts, 3);
      x_fast = solve_over(base, all, false, fastest, &found, {}, asked);
    }
    if (found.feasible) {
      const DesignFix* at_fast = add(all, x_fast, found); // valid until the next add (out may grow)
      const bool fast_feasible = at_fast && at_fast->feasible;
      const std::vector<double> feasible_end = fast_feasible ? at_fast->x : std::vector<double>{}; // on the grid, re-checked
      add(all, solve_over(base, all, true, options, &r, x_fast, asked), r);
      if (fast_feasible) {
        double lo = 0, hi = 1;
        std::optional<DesignFix> best;
        for (int k = 0; k < 6; ++k) { // to 1/64 of the segment
          const double t = 0.5 * (lo + hi);
          std::vector<double> x = x_case;
          for (std::size_t i : all) x[i] = x_case[i] + t * (feasible_end[i] - x_case[i]);
          const std::size_t before = out.size();
          const DesignFix* f = add(all, x, found);
          const bool ok = f && f->feasible;
          if (out.size() > before) {
            if (ok && (!best || f->distance < best->distance)) best = *f;
            out.pop_back(); // only the nearest of the segment is kept
          }
          (ok ? hi : lo) = t;
        }
        if (best) out.push_back(std::move(*best));
      }
    }
  }
  // 3. Each variable alone, where all together found a feasible design (one alone cannot reach
  // what all together do not).
  if (any_feasible())
    for (std::size_t i : all) add({i}, solve_over(base, {i}, true, options, &r, {}, asked), r);
  std::stable_sort(out.begin(), out.end(), [](const DesignFix& a, const DesignFix& b) {
    return a.feasible != b.feasible ? a.feasible : a.distance < b.distance;
  });
  return out;
}

std::vector<DragRelief> drag_relief(const constraints::GearAssessment& a) {
  std::vector<DragRelief> out;
  for (const constraints::ConstraintResult& r : a.constraints)
    if (!r.satisfied() && r.unit == "N m" && r.worst && std::isfinite(r.value)) out.push_back({r.name, r.value, r.limit, *r.worst});
  return out;
}

std::vector<std::string> failing_checks(const constraints::GearAssessment& a) {
  std::vector<std::string> out;
  for (const constraints::ConstraintResult& r : a.constraints)
    if (!r.satisfied()) out.push_back(r.name);
  const model::EngagementResult& design = a.shifts.front().result;
  if (design.outcome != model::Outcome::Engaged) out.push_back("simulation: " + model::name_of(design.outcome));
  else if (!a.alignments.acceptable()) {
    std::ostringstream share;
    share << std::fixed << std::setprecision(2) << a.alignments.bands.failing_fraction() * 100;
    out.push_back("alignments: " + share.str() + " % failing");
  }
  return out;
}

std::vector<std::string> violated_over_bounds(const model::Case& c, const std::vector<model::DragMapPoint>& map) {
  using model::DesignVariable;
  model::Case best = c;
  const model::DesignBounds& b = c.bounds;
  best.cone.angle_rad = b.min(DesignVariable::ConeAngle);
  best.cone.mean_radius_m = b.max(DesignVariable::ConeRadius);
  best.chamfer.angle_rad = b.min(DesignVariable::ChamferAngle);
  best.chamfer.pitch_radius_m = b.max(DesignVariable::ChamferRadius);
  std::vector<std::string> out;
  for (const constraints::ConstraintResult& r : {constraints::sync_capacity(best, map), constraints::block_out(best, map),
                                                 constraints::indexing(best, map)})
    if (!r.satisfied()) out.push_back(r.name);
  return out;
}

std::vector<DesignFix> check_fixes(const model::Case& c, const std::vector<double>& oil_temps_k, const FixRequirements& asked) {
  optim::SolverOptions search; // one thread: the callers run gears in parallel
  search.max_evaluations = 200;
  model::Case searched = c;
  if (!oil_temps_k.empty()) searched.requirements.oil_temperatures_k = oil_temps_k;
  return smallest_fixes(searched, searched.requirements.check_alignments, search, asked);
}

TemperatureCheck check_at_temperature(const model::Case& c, double oil_temp_k) {
  TemperatureCheck out;
  const auto map = model::drag_map(c, {oil_temp_k}, c.requirements.map_speeds);
  out.assessment = constraints::assess_design(c, map, oil_temp_k);
  if (!out.assessment.feasible) { // the nearest feasible design at this temperature, over its drag map
    model::Case at_t = constraints::at_operating_point(c, c.operating.engine_speed_rad_s, oil_temp_k);
    at_t.requirements.oil_temperatures_k = {oil_temp_k};
    optim::SolverOptions search;
    search.max_evaluations = 200;
    out.fixes = smallest_fixes(at_t, c.requirements.check_alignments, search);
  }
  return out;
}

} // namespace syncopt::design
