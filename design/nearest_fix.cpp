#include "design/nearest_fix.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "model/drag_map.hpp"

namespace syncopt::design {
namespace {

// The design problem over the variables in `free` (the others held at the case's values), with
// the squared scaled distance from the case's design as its objective or the base's own.
class RestrictedProblem final : public optim::Problem {
 public:
  RestrictedProblem(SynchroniserProblem& base, std::vector<std::size_t> free, bool nearest)
      : base_(base), free_(std::move(free)), x0_(base.start()), nearest_(nearest) {
    for (const optim::Variable& v : base_.variables()) span_.push_back(v.upper - v.lower);
  }
  std::vector<optim::Variable> variables() const override {
    const std::vector<optim::Variable> all = base_.variables();
    std::vector<optim::Variable> out;
    for (std::size_t i : free_) out.push_back(all[i]);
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
    if (!nearest_) return v;
    v.objective = 0;
    for (std::size_t k = 0; k < free_.size(); ++k) v.objective += std::pow((at[free_[k]] - x0_[free_[k]]) / span_[free_[k]], 2);
    return v;
  }
  bool concurrent_evaluation() const override { return base_.concurrent_evaluation(); }

 private:
  SynchroniserProblem& base_;
  std::vector<std::size_t> free_;
  std::vector<double> x0_, span_;
  bool nearest_;
};

} // namespace

std::vector<double> solve_over(SynchroniserProblem& base, const std::vector<std::size_t>& free, bool nearest,
                               const optim::SolverOptions& options, optim::SolveResult* result) {
  RestrictedProblem problem(base, free, nearest);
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

std::vector<DesignFix> smallest_fixes(const model::Case& c, int alignments, const optim::SolverOptions& options) {
  SynchroniserProblem base(c, c.cone.count, Objective::Design, alignments);
  const std::vector<optim::Variable> variables = base.variables();
  std::vector<std::vector<std::size_t>> searches = {{}};
  for (std::size_t i = 0; i < static_cast<std::size_t>(kGeometryVariables); ++i) searches.front().push_back(i), searches.push_back({i});
  std::vector<DesignFix> out;
  for (const std::vector<std::size_t>& free : searches) {
    if (free.size() == 1 && (out.empty() || !out.front().feasible)) break; // all together found none
    optim::SolveResult r;
    DesignFix f;
    for (std::size_t i : free) f.free.push_back(variables[i].name);
    f.x = solve_over(base, free, true, options, &r);
    // On the manufacturing grid as a drawing states it: a move below half a step is no move, a
    // larger one rounds away from the case's value (deeper into the feasible side of the boundary
    // the solver stopped on), inside the bounds.
    const std::vector<double> x_case = base.start();
    for (std::size_t i = 0; i < static_cast<std::size_t>(kGeometryVariables); ++i) {
      const double step = model::design_variables()[i].manufacturing_step, dx = f.x[i] - x_case[i];
      if (std::abs(dx) < step / 2) f.x[i] = x_case[i];
      else f.x[i] = std::clamp(std::round((dx > 0 ? std::ceil(f.x[i] / step - 1e-9) : std::floor(f.x[i] / step + 1e-9)) * step * 1e9) / 1e9,
                               variables[i].lower, variables[i].upper);
    }
    f.status = r.status;
    f.evaluations = r.evaluations;
    f.distance = scaled_distance(base, f.x);
    const std::vector<double> x0 = base.start();
    for (std::size_t i = 0; i < static_cast<std::size_t>(kGeometryVariables); ++i)
      if (f.x[i] != x0[i])
        f.changes.push_back({std::string(model::design_variables()[i].case_key), variables[i].unit, x0[i], f.x[i]});
    if (f.changes.empty()) continue; // never a no-op
    f.recheck = base.evaluator().recheck(base.evaluator().evaluate(base.design(f.x)));
    f.feasible = f.recheck.feasible;
    out.push_back(std::move(f));
  }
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

std::vector<DesignFix> check_fixes(const model::Case& c, const std::vector<double>& oil_temps_k) {
  optim::SolverOptions search; // one thread: the callers run gears in parallel
  search.max_evaluations = 200;
  model::Case searched = c;
  if (!oil_temps_k.empty()) searched.requirements.oil_temperatures_k = oil_temps_k;
  return smallest_fixes(searched, searched.requirements.check_alignments, search);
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
