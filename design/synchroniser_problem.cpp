#include "syncopt/design/synchroniser_problem.hpp"

#include "syncopt/constraints/registry.hpp"

namespace syncopt::design {
namespace {
model::Case with_cones(model::Case c, int n) {
  c.cone.count = n;
  return c;
}
} // namespace

SynchroniserProblem::SynchroniserProblem(const model::Case& base, int cone_count, Objective objective, int design_alignments)
    : base_(with_cones(base, cone_count)), evaluator_(base_, objective, design_alignments), start_(evaluator_.evaluate(design(start()))) {}

std::vector<optim::Variable> SynchroniserProblem::variables() const {
  std::vector<optim::Variable> out;
  for (const BoundedVariable& v : geometry_variables(base_)) out.push_back({v.name(), v.unit(), v.lower, v.upper, v.value});
  if (evaluator_.objective() == Objective::Worst)
    out.push_back({"worst_time_ms", "ms", 0, base_.solver.max_time_s * 1e3, start_.objective_s * 1e3});
  return out;
}

std::vector<double> SynchroniserProblem::start() const {
  std::vector<double> x;
  for (const BoundedVariable& v : geometry_variables(base_)) x.push_back(v.value);
  if (evaluator_.objective() == Objective::Worst && !start_.points.empty()) x.push_back(start_.objective_s * 1e3);
  return x;
}

std::vector<std::string> SynchroniserProblem::constraint_names() const {
  std::vector<std::string> names = constraints::optimiser_condition_names(base_);
  const std::size_t n = evaluator_.points().size();
  for (std::size_t i = 0; i < n; ++i) names.push_back("engages_" + std::to_string(i + 1));
  if (evaluator_.objective() != Objective::Design)
    for (std::size_t i = 0; i < n; ++i) names.push_back("thermal_" + std::to_string(i + 1));
  if (evaluator_.objective() == Objective::Worst)
    for (std::size_t i = 0; i < n; ++i) names.push_back("epigraph_" + std::to_string(i + 1));
  return names;
}

model::Case SynchroniserProblem::design(const std::vector<double>& x) const { return with_geometry(base_, x); }

optim::PointValues SynchroniserProblem::evaluate(const std::vector<double>& x) { return values_of(evaluator_.evaluate(design(x)), x); }

optim::PointValues SynchroniserProblem::values_of(const DesignEvaluation& e, const std::vector<double>& x) const {
  optim::PointValues v;
  for (const auto& r : constraints::optimiser_conditions({e.design, evaluator_.drag_map(), e.shifts})) v.constraints.push_back(r.margin - extra_margin_);
  for (const PointResult& p : e.points) v.constraints.push_back(p.margin());
  // One thermal condition per envelope point: the registry's thermal above weighs the design
  // and severe shifts, and a maximum over every point would be a kink for Ipopt.
  if (e.envelope)
    for (const PointResult& p : e.points) v.constraints.push_back(constraints::thermal(e.design, {p.evidence}).margin);
  if (evaluator_.objective() == Objective::Worst) {
    const double t_s = x.at(kGeometryVariables) * 1e-3;
    for (const PointResult& p : e.points) v.constraints.push_back((t_s - p.time_s) / p.point.time_limit_s);
    v.objective = t_s;
  } else {
    v.objective = e.objective_s;
  }
  return v;
}

bool SynchroniserProblem::constraint_gradient(int i, const std::vector<double>& x, std::vector<double>& grad) {
  if (!closed_form_gradient(i, design(x), grad)) return false;
  grad.resize(x.size(), 0.0); // the epigraph variable enters no closed-form condition
  return true;
}

namespace {
// The registry's spec of optimiser condition i, if it is one of the registry's.
const constraints::ConstraintSpec* spec_of(int i, const model::Case& c) {
  int index = 0;
  for (const constraints::ConstraintSpec* s : constraints::constraints_for(c)) {
    const int count = s->terms ? static_cast<int>(s->term_names.size()) : 1;
    if (i < index + count) return s;
    index += count;
  }
  return nullptr; // engagement and epigraph conditions need the simulations
}
} // namespace

bool SynchroniserProblem::closed_form_gradient(int i, const model::Case& d, std::vector<double>& grad) const {
  const constraints::ConstraintSpec* s = spec_of(i, d);
  if (!s || s->simulated()) return false;
  const std::vector<constraints::ShiftEvidence> no_shifts;
  const auto conditions = constraints::optimiser_conditions({d, evaluator_.drag_map(), no_shifts});
  const auto& g = conditions.at(static_cast<std::size_t>(i)).gradient;
  if (!g) return false;
  grad.assign(kGeometryVariables, 0.0);
  for (const model::DesignVariableInfo& v : model::design_variables()) grad[model::index_of(v.id)] = (*g)[v.id] * v.si_per_unit;
  return true;
}

std::optional<double> SynchroniserProblem::closed_form_margin(int i, const model::Case& d) const {
  const constraints::ConstraintSpec* s = spec_of(i, d);
  if (!s || s->simulated()) return std::nullopt;
  const std::vector<constraints::ShiftEvidence> no_shifts;
  return constraints::optimiser_conditions({d, evaluator_.drag_map(), no_shifts}).at(static_cast<std::size_t>(i)).margin - extra_margin_;
}

} // namespace syncopt::design
