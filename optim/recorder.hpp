#pragma once
// The shared bookkeeping of every back end: scaling to [0, 1], caching the last point (back
// ends ask for the objective and the constraints separately), finite differences, recording.

#include <exception>
#include <limits>
#include <vector>

#include "syncopt/optim/problem.hpp"
#include "syncopt/optim/solve.hpp"

namespace syncopt::optim {

class Recorder {
 public:
  Recorder(Problem& p, const SolverOptions& o);

  int n() const { return static_cast<int>(vars_.size()); }
  int m() const { return static_cast<int>(names_.size()); }
  std::vector<double> unscale(const double* u) const;
  std::vector<double> scale(const std::vector<double>& x) const;

  /// Values at scaled point u, recorded. The last few points are cached: back ends ask for the
  /// objective and the constraints separately, and the finite differences of the objective and
  /// of a constraint without a gradient visit the same points.
  PointValues at(const double* u);
  /// Values at several scaled points, in order, recorded in that order; the points not cached
  /// are evaluated together on up to SolverOptions::threads threads where the problem allows.
  std::vector<PointValues> at_all(const std::vector<std::vector<double>>& points);
  /// Forward-difference gradient of the objective at u (scaled).
  void objective_gradient(const double* u, double* grad);
  /// Gradient of constraint i w.r.t. the scaled variables: analytic when the problem has one.
  void constraint_gradient(int i, const double* u, double* grad);

  /// A new start; the first start's count includes the first point, evaluated before it begins
  /// (to scale the objective).
  void begin_start(int start) {
    start_ = start;
    start_first_ = start == 0 ? 0 : record_.size();
  }
  /// The evaluations recorded since the current start began: what its budget counts.
  std::size_t start_evaluations() const { return record_.size() - start_first_; }
  const std::vector<Evaluation>& record() const { return record_; }
  bool feasible(const PointValues& v) const;
  double objective_scale() const { return objective_scale_; }
  void set_objective_scale(double s) { objective_scale_ = s; }

  std::exception_ptr error; ///< an exception caught inside a callback, rethrown after the solve

 private:
  bool cached(const double* u, PointValues* v) const;
  PointValues computed(const double* u) const;       // evaluated and checked, not recorded
  PointValues remember(const double* u, PointValues v); // recorded and cached
  /// The forward-difference points of u, one per variable (stepping inwards at the upper bound).
  std::vector<std::vector<double>> difference_points(const double* u, std::vector<double>& steps) const;

  Problem& problem_;
  SolverOptions options_;
  std::vector<Variable> vars_;
  std::vector<std::string> names_;
  struct Cached {
    std::vector<double> u;
    PointValues values;
  };
  std::vector<Cached> cache_; ///< most recent last
  static constexpr std::size_t kCacheSize = 16;
  // At least a finite-difference stencil and its centre: each constraint without a closed-form
  // gradient differences the same n + 1 points, which must still be held for the next one.
  std::size_t cache_capacity_ = kCacheSize;
  int start_ = 0;
  std::size_t start_first_ = 0;
  double objective_scale_ = 1;
  double best_feasible_ = std::numeric_limits<double>::quiet_NaN(); ///< for SolverOptions::progress
  std::vector<Evaluation> record_;
};

} // namespace syncopt::optim
