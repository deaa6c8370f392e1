#include "syncopt/design/transmission_problem.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace syncopt::design {
namespace {

// A side's cache holds its recent points: a solve revisits the last few (a line search, a finite
// difference's centre), never thousands.
constexpr std::size_t kCachedPointsPerSide = 256;

} // namespace

TransmissionProblem::TransmissionProblem(const std::vector<TransmissionSideSpec>& sides, Objective objective, int design_alignments) {
  std::map<std::string, int> shared; // sleeve -> its pitch diameter's joint index; "supply" or "piston" names -> theirs
  // A half's supply [bar] or a synchroniser's piston [mm] where the side's case bounds it (M48):
  // one variable for every side that shares it, within all their bounds.
  auto add_actuator = [&](const TransmissionSideSpec& s, bool supply, std::map<std::string, int>& known) -> int {
    const model::DesignBounds& b = s.scoped.bounds;
    const std::optional<double> low = supply ? b.supply_pressure_min_pa : b.piston_diameter_min_m;
    const std::optional<double> high = supply ? b.supply_pressure_max_pa : b.piston_diameter_max_m;
    if (!low || !high) return -1;
    const double unit = supply ? 1e5 : 1e-3;
    const double value = (supply ? s.scoped.actuator.supply_pressure_pa : s.scoped.actuator.piston_diameter_m) / unit;
    const int gear = s.scoped.gear.number;
    const auto& shafts = s.scoped.transmission.gear_shaft;
    const std::string owner = supply ? (gear <= static_cast<int>(shafts.size()) ? "input_shaft" + std::to_string(s.scoped.transmission.shaft_of(gear))
                                                                                 : "gear" + std::to_string(gear))
                                     : (s.sleeve.empty() ? "gear" + std::to_string(gear) : s.sleeve);
    const std::string name = owner + (supply ? ".supply_pressure_bar" : ".piston_diameter_mm");
    if (auto it = known.find(name); it != known.end()) {
      optim::Variable& joint = variables_[static_cast<std::size_t>(it->second)];
      joint.lower = std::max(joint.lower, *low / unit);
      joint.upper = std::min(joint.upper, *high / unit);
      return it->second;
    }
    known[name] = static_cast<int>(variables_.size());
    variables_.push_back({name, supply ? "bar" : "mm", *low / unit, *high / unit, value});
    return known[name];
  };
  for (const TransmissionSideSpec& s : sides) {
    sides_.push_back(std::make_unique<SynchroniserProblem>(s.scoped, s.cone_count, objective, design_alignments));
    weights_.push_back(s.weight);
    const std::vector<optim::Variable> own = sides_.back()->variables();
    const std::string gear = "gear" + std::to_string(s.scoped.gear.number);
    std::array<int, model::kDesignVariableCount> index{};
    for (std::size_t v = 0; v < model::kDesignVariableCount; ++v) {
      const bool pitch = v == model::index_of(model::DesignVariable::ChamferRadius);
      if (pitch && !s.sleeve.empty()) {
        if (auto it = shared.find(s.sleeve); it != shared.end()) {
          // One variable for the sleeve: within every side's bounds.
          optim::Variable& joint = variables_[static_cast<std::size_t>(it->second)];
          joint.lower = std::max(joint.lower, own[v].lower);
          joint.upper = std::min(joint.upper, own[v].upper);
          index[v] = it->second;
          continue;
        }
        shared[s.sleeve] = static_cast<int>(variables_.size());
      }
      optim::Variable joint = own[v];
      joint.name = (pitch && !s.sleeve.empty() ? s.sleeve : gear) + "." + own[v].name;
      index[v] = static_cast<int>(variables_.size());
      variables_.push_back(joint);
    }
    index_.push_back(index);
    actuator_index_.push_back({add_actuator(s, true, shared), add_actuator(s, false, shared)});
    const std::vector<std::string> names = sides_.back()->constraint_names();
    for (std::size_t i = 0; i < names.size(); ++i) {
      names_.push_back(gear + "." + names[i]);
      constraint_of_.push_back({sides_.size() - 1, static_cast<int>(i)});
    }
  }
  if (objective == Objective::Worst) {
    // One epigraph variable t over every side's points (M49): the slowest cycle shift of all.
    double upper_ms = 0, start_ms = 0;
    for (const auto& side : sides_) {
      upper_ms = std::max(upper_ms, side->variables().back().upper);
      start_ms = std::max(start_ms, side->start_evaluation().objective_s * 1e3);
    }
    worst_index_ = static_cast<int>(variables_.size());
    variables_.push_back({"worst_time_ms", "ms", 0, upper_ms, start_ms});
  }
  for (optim::Variable& v : variables_) {
    if (!(v.lower < v.upper)) throw std::invalid_argument("the sides of " + v.name + " have no common range of bounds");
    v.start = std::clamp(v.start, v.lower, v.upper);
  }
  cache_.resize(sides_.size());
}

std::vector<double> TransmissionProblem::start() const {
  std::vector<double> x;
  for (const optim::Variable& v : variables_) x.push_back(v.start);
  return x;
}

std::vector<int> TransmissionProblem::actuator_variables() const {
  std::vector<int> out;
  for (const auto& a : actuator_index_)
    for (int i : a)
      if (i >= 0 && std::find(out.begin(), out.end(), i) == out.end()) out.push_back(i);
  std::sort(out.begin(), out.end());
  return out;
}

model::Case TransmissionProblem::side_design(std::size_t k, const std::vector<double>& x) const {
  model::Case d = sides_[k]->design(side_x(k, x));
  const auto [supply, piston] = actuator_index_[k];
  if (supply >= 0) d.actuator.supply_pressure_pa = x.at(static_cast<std::size_t>(supply)) * 1e5;
  if (piston >= 0) d.actuator.piston_diameter_m = x.at(static_cast<std::size_t>(piston)) * 1e-3;
  // A stated F_A was P_IN A_S of the case's actuator (within 5 %, the loader's rule): it follows it.
  if ((supply >= 0 || piston >= 0) && d.actuator.max_sleeve_force_n) d.actuator.max_sleeve_force_n.reset();
  return d;
}

std::vector<double> TransmissionProblem::side_key(std::size_t k, const std::vector<double>& x) const {
  std::vector<double> key = side_x(k, x);
  for (int i : actuator_index_[k]) key.push_back(i >= 0 ? x.at(static_cast<std::size_t>(i)) : 0.0);
  return key;
}

std::vector<double> TransmissionProblem::side_x(std::size_t k, const std::vector<double>& x) const {
  std::vector<double> out;
  for (int i : index_[k]) out.push_back(x.at(static_cast<std::size_t>(i)));
  return out;
}

optim::PointValues TransmissionProblem::evaluate(const std::vector<double>& x) {
  ++joint_evaluations_;
  optim::PointValues out;
  for (std::size_t k = 0; k < sides_.size(); ++k) {
    const std::vector<double> sx = side_x(k, x), key = side_key(k, x);
    optim::PointValues values;
    bool cached = false;
    {
      std::lock_guard<std::mutex> hold(lock_);
      if (auto it = cache_[k].find(key); it != cache_[k].end()) values = it->second, cached = true;
    }
    if (!cached) {
      const DesignEvaluation e = sides_[k]->evaluator().evaluate(side_design(k, x));
      long runs = static_cast<long>(e.shifts.size()) - (e.envelope ? 0 : 1); // the design objective's shift is points[0]'s
      for (const PointResult& p : e.points) runs += p.engaged_alignments + p.failed_alignments;
      std::vector<double> at_zero = sx; // a worst-case side's t: 0 here, added per call below
      if (worst_index_ >= 0) at_zero.push_back(0.0);
      values = sides_[k]->values_of(e, at_zero);
      ++side_evaluations_;
      engagements_ += runs;
      std::lock_guard<std::mutex> hold(lock_);
      if (cache_[k].size() >= kCachedPointsPerSide) cache_[k].clear();
      cache_[k].emplace(key, values);
    }
    if (!values.ok) {
      out.ok = false;
      out.error = "gear " + std::to_string(sides_[k]->design(sx).gear.number) + ": " + values.error;
    }
    if (worst_index_ >= 0) {
      // The side's epigraph conditions (t - T_p) / T_p,limit, its last ones, cached at t = 0.
      const double t_s = x.at(static_cast<std::size_t>(worst_index_)) * 1e-3;
      const std::vector<EnvelopePoint>& points = sides_[k]->evaluator().points();
      const std::size_t first = values.constraints.size() - points.size();
      for (std::size_t p = 0; p < points.size(); ++p) values.constraints[first + p] += t_s / points[p].time_limit_s;
      out.objective = t_s;
    } else {
      out.objective += weights_[k] * values.objective;
    }
    out.constraints.insert(out.constraints.end(), values.constraints.begin(), values.constraints.end());
  }
  return out;
}

bool TransmissionProblem::constraint_gradient(int i, const std::vector<double>& x, std::vector<double>& grad) {
  const auto [k, local] = constraint_of_.at(static_cast<std::size_t>(i));
  const model::Case d = side_design(k, x);
  std::vector<double> side_grad;
  if (!sides_[k]->closed_form_gradient(local, d, side_grad)) return false;
  grad.assign(variables_.size(), 0.0);
  for (std::size_t v = 0; v < model::kDesignVariableCount && v < side_grad.size(); ++v)
    grad[static_cast<std::size_t>(index_[k][v])] += side_grad[v];
  // The actuator's entries: a central difference of the closed form itself, no simulation (the
  // closed forms, (M41) among them, are smooth in P_IN and D_S).
  for (int a : actuator_index_[k]) {
    if (a < 0) continue;
    const double h = 1e-6 * std::max(1.0, std::abs(x.at(static_cast<std::size_t>(a))));
    std::vector<double> up = x, down = x;
    up[static_cast<std::size_t>(a)] += h;
    down[static_cast<std::size_t>(a)] -= h;
    const std::optional<double> m_up = sides_[k]->closed_form_margin(local, side_design(k, up));
    const std::optional<double> m_down = sides_[k]->closed_form_margin(local, side_design(k, down));
    if (!m_up || !m_down) return false;
    grad[static_cast<std::size_t>(a)] += (*m_up - *m_down) / (2 * h);
  }
  return true;
}

} // namespace syncopt::design
