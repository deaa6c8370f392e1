#include "syncopt/design/prices.hpp"
#include "syncopt/common/input_error.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "syncopt/cases/case_schema.hpp"
#include "syncopt/optim/backend.hpp"
#include "syncopt/design/synchroniser_problem.hpp"

namespace syncopt::design {
namespace {

// The problem with each condition's margin lowered by its offset: a required margin raised.
class OffsetProblem final : public optim::Problem {
 public:
  OffsetProblem(optim::Problem& base, std::vector<double> offsets) : base_(base), offsets_(std::move(offsets)) {}
  std::vector<optim::Variable> variables() const override { return base_.variables(); }
  std::vector<std::string> constraint_names() const override { return base_.constraint_names(); }
  optim::PointValues evaluate(const std::vector<double>& x) override {
    optim::PointValues v = base_.evaluate(x);
    for (std::size_t i = 0; i < v.constraints.size() && i < offsets_.size(); ++i) v.constraints[i] -= offsets_[i];
    return v;
  }
  bool constraint_gradient(int i, const std::vector<double>& x, std::vector<double>& grad) override {
    return base_.constraint_gradient(i, x, grad);
  }
  bool concurrent_evaluation() const override { return base_.concurrent_evaluation(); }

 private:
  optim::Problem& base_;
  std::vector<double> offsets_;
};

// Elastic: the sum of squared shortfalls of every condition, no constraints.
class ViolationProblem final : public optim::Problem {
 public:
  explicit ViolationProblem(optim::Problem& base) : base_(base) {}
  std::vector<optim::Variable> variables() const override { return base_.variables(); }
  std::vector<std::string> constraint_names() const override { return {}; }
  optim::PointValues evaluate(const std::vector<double>& x) override {
    const optim::PointValues v = base_.evaluate(x);
    optim::PointValues out;
    out.ok = v.ok;
    out.error = v.error;
    for (double m : v.constraints)
      if (m < 0) out.objective += m * m;
    return out;
  }
  bool concurrent_evaluation() const override { return base_.concurrent_evaluation(); }

 private:
  optim::Problem& base_;
};

struct Solved {
  bool feasible = false;
  double objective_s = 0;
  std::vector<double> x, margins, multipliers;
};

optim::SolverOptions solver_options(const PriceOptions& o, optim::Backend backend) {
  optim::SolverOptions so;
  so.backend = backend;
  so.max_evaluations = o.max_evaluations;
  so.threads = o.threads;
  return so;
}

// The prices are the constraints' multipliers: the first back end that returns them (Ipopt).
optim::Backend pricing_backend() {
  const optim::BackendInfo* b = optim::backend_with(&optim::BackendCapabilities::multipliers);
  if (b == nullptr) throw std::logic_error("no optimiser back end returns multipliers; prices need one");
  return b->id;
}

// The pricing back end over a design problem from its start, the conditions' margins lowered by `offsets`.
Solved solve_problem(SynchroniserProblem& problem, const PriceOptions& o, std::vector<double> offsets = {}) {
  OffsetProblem offset(problem, std::move(offsets));
  const optim::SolveResult r = optim::solve(offset, solver_options(o, pricing_backend()));
  Solved s;
  s.feasible = r.feasible;
  s.objective_s = r.values.objective;
  s.x = r.x;
  s.margins = r.values.constraints;
  s.multipliers = r.multipliers;
  return s;
}

// The same over `c`'s design problem with `cones`, from `start` (every geometry variable in its
// unit) where given.
Solved solve_case(const model::Case& c, int cones, Objective objective, const PriceOptions& o, const std::vector<double>* start,
                  std::vector<double> offsets = {}) {
  SynchroniserProblem problem(start ? with_geometry(c, *start) : c, cones, objective, o.alignments);
  return solve_problem(problem, o, std::move(offsets));
}

// The optimum's change per step from re-solves at +step and -step (one-sided where one fails).
void priced(Price& p, const Solved& plus, const Solved& minus, double reference_s) {
  if (plus.feasible && minus.feasible) p.change_s = 0.5 * (plus.objective_s - minus.objective_s);
  else if (plus.feasible) p.change_s = plus.objective_s - reference_s, p.one_sided = true;
  else if (minus.feasible) p.change_s = reference_s - minus.objective_s, p.one_sided = true;
  else p.note = "no feasible optimum either side";
}

// Candidates outside the geometry and their steps: the supply pressure, the chamfer friction.
const std::vector<std::pair<std::string, double>>& candidates() {
  static const std::vector<std::pair<std::string, double>> list = {{"actuator.supply_pressure_bar", 1.0}, {"chamfer.friction", -0.01}};
  return list;
}

// `c` with a number key moved by `by` in its file unit.
model::Case with_key_moved(const model::Case& c, const cases::KeySpec& spec, double by) {
  model::Case m = c;
  const double value = (*spec.si(m) - spec.offset) / spec.scale;
  spec.set_si(m, (value + by) * spec.scale + spec.offset);
  return m;
}

// The violated margins' change at x when the case or the cone count changes (one evaluation).
MarginRelief relief_at(const std::string& what, double step, const std::string& unit, const model::Case& moved, int cones,
                       Objective objective, int alignments, const std::vector<double>& x,
                       const std::vector<std::pair<std::size_t, double>>& violated, const std::vector<std::string>& names) {
  SynchroniserProblem problem(moved, cones, objective, alignments);
  const optim::PointValues v = problem.evaluate(x);
  MarginRelief r{what, step, unit, {}};
  for (const auto& [i, m] : violated)
    if (i < v.constraints.size()) r.changes.emplace_back(names[i], v.constraints[i] - m);
  return r;
}

} // namespace

GearPrices gear_prices(const model::Case& c, Objective objective, const PriceOptions& o) {
  if (objective == Objective::Worst)
    throw common::InputError("objective", "prices are of the design or the mean objective; worst's epigraph variable has none of its own");
  GearPrices out;
  out.gear = c.gear.number;
  out.objective = objective;
  const std::vector<BoundedVariable> variables = geometry_variables(c);
  for (const BoundedVariable& v : variables) out.variables.push_back(v.name());
  SynchroniserProblem problem(c, c.cone.count, objective, o.alignments);
  out.case_s = problem.start_evaluation().objective_s;
  const std::vector<std::string> names = problem.constraint_names();

  const Solved base = solve_problem(problem, o);
  if (!base.feasible) {
    ViolationProblem violation(problem); // COBYLA: the squared shortfalls have kinks at zero
    const optim::SolveResult r = optim::solve(violation, solver_options(o, optim::Backend::NLopt));
    LeastViolation least;
    least.x = r.x;
    least.total = r.values.objective;
    const optim::PointValues v = problem.evaluate(r.x);
    for (std::size_t i = 0; i < v.constraints.size() && i < names.size(); ++i) {
      if (v.constraints[i] >= 0) continue;
      // An envelope point's condition ("engages_3") names its point.
      std::string name = names[i];
      const auto underscore = name.rfind('_');
      const std::size_t n = std::strtoul(name.c_str() + underscore + 1, nullptr, 10);
      if (problem.evaluator().objective() != Objective::Design && underscore != std::string::npos && n >= 1 &&
          n <= problem.evaluator().points().size() && (name.rfind("engages_", 0) == 0 || name.rfind("thermal_", 0) == 0))
        name += " (" + problem.evaluator().points()[n - 1].label() + ")";
      least.violated.emplace_back(name, v.constraints[i]);
    }
    // What a step beyond each bound it sits on, or outside the geometry, restores of them.
    std::vector<std::pair<std::size_t, double>> violated_at;
    for (std::size_t i = 0; i < v.constraints.size() && i < names.size(); ++i)
      if (v.constraints[i] < 0) violated_at.emplace_back(i, v.constraints[i]);
    for (std::size_t i = 0; i < variables.size(); ++i) {
      const BoundedVariable& b = variables[i];
      const double span = b.upper - b.lower, step = 10 * b.info->manufacturing_step;
      const bool at_upper = least.x[i] >= b.upper - 1e-3 * span, at_lower = least.x[i] <= b.lower + 1e-3 * span;
      if (!at_upper && !at_lower) continue;
      std::vector<double> beyond = least.x;
      beyond[i] += at_upper ? step : -step;
      const optim::PointValues w = problem.evaluate(beyond);
      MarginRelief r{std::string(at_upper ? b.info->max_key : b.info->min_key), at_upper ? step : -step, b.unit(), {}};
      for (const auto& [k, m] : violated_at)
        if (k < w.constraints.size()) r.changes.emplace_back(names[k], w.constraints[k] - m);
      least.reliefs.push_back(std::move(r));
    }
    for (const auto& [key, step] : candidates()) {
      const cases::KeySpec* spec = cases::find_key(key);
      least.reliefs.push_back(relief_at(key, step, std::string(spec->unit), with_key_moved(c, *spec, step), c.cone.count, objective,
                                        o.alignments, least.x, violated_at, names));
    }
    if (c.cone.count < 3)
      least.reliefs.push_back(relief_at("cone.count", 1, "", c, c.cone.count + 1, objective, o.alignments, least.x, violated_at, names));
    out.least = std::move(least);
    return out;
  }
  out.feasible = true;
  out.x = base.x;
  out.optimum_s = base.objective_s;
  const std::vector<double>& x = base.x;

  // Each active condition: its required margin raised and lowered by the step.
  for (std::size_t i = 0; i < names.size() && i < base.margins.size(); ++i) {
    if (base.margins[i] > o.active_margin) continue;
    Price p;
    p.kind = Price::Kind::Condition;
    p.what = names[i];
    p.step = o.margin_step;
    p.unit = "margin";
    if (i < base.multipliers.size()) p.multiplier_change_s = base.multipliers[i] * o.margin_step;
    std::vector<double> up(names.size(), 0.0), down(names.size(), 0.0);
    up[i] = o.margin_step, down[i] = -o.margin_step;
    priced(p, solve_case(c, c.cone.count, objective, o, &x, up), solve_case(c, c.cone.count, objective, o, &x, down), base.objective_s);
    out.prices.push_back(std::move(p));
  }
  // Each bound the optimum sits on: moved out (more room) and in by ten manufacturing steps.
  for (std::size_t i = 0; i < variables.size(); ++i) {
    const BoundedVariable& v = variables[i];
    const double span = v.upper - v.lower;
    const bool at_upper = x[i] >= v.upper - 1e-3 * span, at_lower = x[i] <= v.lower + 1e-3 * span;
    if (!at_upper && !at_lower) continue;
    Price p;
    p.kind = Price::Kind::Bound;
    p.what = std::string(at_upper ? v.info->max_key : v.info->min_key);
    p.unit = v.unit();
    const double step = 10 * v.info->manufacturing_step; // 0.1 deg, 1 mm
    p.step = at_upper ? step : -step;
    auto moved = [&](double by) {
      model::Case m = c;
      const double si = by * v.info->si_per_unit;
      if (at_upper) m.bounds.max(v.info->id) += si;
      else m.bounds.min(v.info->id) += si;
      return m;
    };
    priced(p, solve_case(moved(p.step), c.cone.count, objective, o, &x), solve_case(moved(-p.step), c.cone.count, objective, o, &x),
           base.objective_s);
    out.prices.push_back(std::move(p));
  }
  // Candidates outside the geometry.
  for (const auto& [key, step] : candidates()) {
    const cases::KeySpec* spec = cases::find_key(key);
    model::Case copy = c;
    if (!spec || !spec->si(copy)) throw std::logic_error("price key " + key + " is not a number of the case");
    const double value = (*spec->si(copy) - spec->offset) / spec->scale;
    Price p;
    p.what = key;
    p.step = step;
    p.unit = std::string(spec->unit);
    auto moved = [&](double by) { return with_key_moved(c, *spec, by); };
    if (!spec->accepts(value + step) || !spec->accepts(value - step)) {
      p.note = "a step of " + std::to_string(step) + " leaves the key's accepted range";
    } else {
      priced(p, solve_case(moved(step), c.cone.count, objective, o, &x), solve_case(moved(-step), c.cone.count, objective, o, &x),
             base.objective_s);
    }
    out.prices.push_back(std::move(p));
  }
  if (c.cone.count < 3) {
    Price p;
    p.what = "cone.count";
    p.step = 1;
    p.one_sided = true;
    const Solved more = solve_case(c, c.cone.count + 1, objective, o, &x);
    if (more.feasible) p.change_s = more.objective_s - base.objective_s;
    else p.note = "no feasible optimum with " + std::to_string(c.cone.count + 1) + " cones";
    out.prices.push_back(std::move(p));
  }
  return out;
}

} // namespace syncopt::design
