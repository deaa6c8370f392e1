#pragma once
// The transmission's design problem (docs/model.md section 17): every synchroniser side at once,
// as an optim::Problem over the sides' SynchroniserProblems. Each side keeps its own cone angle,
// cone diameter and chamfer angle; a synchroniser's spline pitch diameter is one variable for all
// its sides, and where the case bounds them (M48) its piston diameter is one too and each half's
// supply pressure one for the half's sides. Objective: the sides' objectives weighted by the cycle (M46); constraints: every
// side's, named by its gear. A side's values depend only on its own variables, so evaluate()
// evaluates only the sides whose variables changed (a finite difference in one side's variable
// costs that side alone): the engagements per joint evaluation are a sum over the sides.

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "syncopt/design/synchroniser_problem.hpp"

namespace syncopt::design {

struct TransmissionSideSpec {
  model::Case scoped;        ///< the side's gear judged over its scope (the cycle's envelope)
  int cone_count = 1;
  double weight = 0;         ///< its share of the objective (the cycle's)
  std::string sleeve;        ///< the synchroniser whose pitch diameter it shares ("" or unique: its own)
};

class TransmissionProblem final : public optim::Problem {
 public:
  /// Objective::Design: each side's design shift; Mean: each side's envelope mean, both weighted
  /// (M46); Worst: one epigraph variable `worst_time_ms` (the last) above every side's points (M49).
  TransmissionProblem(const std::vector<TransmissionSideSpec>& sides, Objective objective, int design_alignments = 8);

  std::vector<optim::Variable> variables() const override { return variables_; }
  std::vector<std::string> constraint_names() const override { return names_; }
  optim::PointValues evaluate(const std::vector<double>& x) override;
  bool constraint_gradient(int i, const std::vector<double>& x, std::vector<double>& grad) override;
  bool concurrent_evaluation() const override { return true; }

  std::size_t side_count() const { return sides_.size(); }
  /// Side k's four geometry values in x (its own, and its sleeve's pitch diameter).
  std::vector<double> side_x(std::size_t k, const std::vector<double>& x) const;
  /// Side k's design at x: its geometry, and its half's supply and its piston where they vary.
  model::Case side_design(std::size_t k, const std::vector<double>& x) const;
  /// The joint indices of the actuator's variables (supplies, pistons; empty where none varies).
  std::vector<int> actuator_variables() const;
  const SynchroniserProblem& side(std::size_t k) const { return *sides_[k]; }
  double weight(std::size_t k) const { return weights_[k]; }
  /// The joint index of side k's variable v.
  int index_of(std::size_t k, model::DesignVariable v) const { return index_[k][model::index_of(v)]; }
  std::vector<double> start() const;
  /// What the structure saved, counted over every evaluate(): side evaluations run (cache
  /// misses), side evaluations a joint evaluation would need without the structure (sides x
  /// joint evaluations), and engagements simulated.
  long side_evaluations() const { return side_evaluations_; }
  long side_evaluations_without_structure() const { return joint_evaluations_ * static_cast<long>(sides_.size()); }
  long engagements() const { return engagements_; }

 private:
  std::vector<std::unique_ptr<SynchroniserProblem>> sides_;
  std::vector<double> weights_;
  std::vector<std::array<int, model::kDesignVariableCount>> index_;
  /// Per side: the joint index of its half's supply pressure [bar] and its piston diameter [mm]; -1: fixed.
  std::vector<std::array<int, 2>> actuator_index_;
  int worst_index_ = -1; ///< the epigraph variable's joint index (Objective::Worst)
  std::vector<double> side_key(std::size_t k, const std::vector<double>& x) const; ///< its cache's key
  std::vector<optim::Variable> variables_;
  std::vector<std::string> names_;
  std::vector<std::pair<std::size_t, int>> constraint_of_; ///< joint constraint -> (side, its constraint)
  std::mutex lock_;
  std::vector<std::map<std::vector<double>, optim::PointValues>> cache_; ///< per side, by its x
  std::atomic<long> side_evaluations_{0}, joint_evaluations_{0}, engagements_{0};
};

} // namespace syncopt::design
