#include "syncopt/design/transmission_problem.hpp"

#include <algorithm>
#include <stdexcept>

namespace syncopt::design {
namespace {

// A side's cache holds its recent points: a solve revisits the last few (a line search, a finite
// difference's centre), never thousands.
constexpr std::size_t kCachedPointsPerSide = 256;

} // namespace

TransmissionProblem::TransmissionProblem(const std::vector<TransmissionSideSpec>& sides, Objective objective, int design_alignments) {
  if (objective == Objective::Worst) throw std::invalid_argument("the transmission's objective is the design shifts' or the envelopes' weighted mean");
  std::map<std::string, int> shared; // sleeve -> its pitch diameter's joint index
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
    const std::vector<std::string> names = sides_.back()->constraint_names();
    for (std::size_t i = 0; i < names.size(); ++i) {
      names_.push_back(gear + "." + names[i]);
      constraint_of_.push_back({sides_.size() - 1, static_cast<int>(i)});
    }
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

std::vector<double> TransmissionProblem::side_x(std::size_t k, const std::vector<double>& x) const {
  std::vector<double> out;
  for (int i : index_[k]) out.push_back(x.at(static_cast<std::size_t>(i)));
  return out;
}

optim::PointValues TransmissionProblem::evaluate(const std::vector<double>& x) {
  ++joint_evaluations_;
  optim::PointValues out;
  for (std::size_t k = 0; k < sides_.size(); ++k) {
    const std::vector<double> sx = side_x(k, x);
    optim::PointValues values;
    bool cached = false;
    {
      std::lock_guard<std::mutex> hold(lock_);
      if (auto it = cache_[k].find(sx); it != cache_[k].end()) values = it->second, cached = true;
    }
    if (!cached) {
      const DesignEvaluation e = sides_[k]->evaluator().evaluate(sides_[k]->design(sx));
      long runs = static_cast<long>(e.shifts.size()) - (e.envelope ? 0 : 1); // the design objective's shift is points[0]'s
      for (const PointResult& p : e.points) runs += p.engaged_alignments + p.failed_alignments;
      values = sides_[k]->values_of(e, sx);
      ++side_evaluations_;
      engagements_ += runs;
      std::lock_guard<std::mutex> hold(lock_);
      if (cache_[k].size() >= kCachedPointsPerSide) cache_[k].clear();
      cache_[k].emplace(sx, values);
    }
    if (!values.ok) {
      out.ok = false;
      out.error = "gear " + std::to_string(sides_[k]->design(sx).gear.number) + ": " + values.error;
    }
    out.objective += weights_[k] * values.objective;
    out.constraints.insert(out.constraints.end(), values.constraints.begin(), values.constraints.end());
  }
  return out;
}

bool TransmissionProblem::constraint_gradient(int i, const std::vector<double>& x, std::vector<double>& grad) {
  const auto [k, local] = constraint_of_.at(static_cast<std::size_t>(i));
  std::vector<double> side_grad;
  if (!sides_[k]->constraint_gradient(local, side_x(k, x), side_grad)) return false;
  grad.assign(variables_.size(), 0.0);
  for (std::size_t v = 0; v < model::kDesignVariableCount && v < side_grad.size(); ++v)
    grad[static_cast<std::size_t>(index_[k][v])] += side_grad[v];
  return true;
}

} // namespace syncopt::design
