#pragma once
// Bounded nonlinear least squares: min 1/2 sum rho(r_i(x)^2) over named, bounded variables, with
// the Gauss-Newton covariance of the answer. It knows nothing of what the residuals measure.
// The one adapter to Ceres Solver is optim/ceres_least_squares.cpp.

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Dense>

#include "syncopt/common/enum_names.hpp"
#include "syncopt/optim/problem.hpp"
#include "syncopt/parallel/cancellation.hpp"

namespace syncopt::optim {

class LeastSquaresProblem {
 public:
  virtual ~LeastSquaresProblem() = default;
  virtual std::vector<Variable> variables() const = 0;
  /// The number of residuals, the same at every point.
  virtual int residual_count() const = 0;
  /// r(x), already weighted (divided by each measurement's standard deviation); false with a
  /// reason where the model cannot evaluate x (the solver then takes a shorter step).
  virtual bool residuals(const std::vector<double>& x, std::vector<double>& r, std::string& error) = 0;
  /// True when residuals() may run on several threads at once: a Jacobian's columns then run together.
  virtual bool concurrent_evaluation() const { return false; }
};

/// A loss that lowers the weight of large residuals (outliers): rho(s) of s = r^2, scale a.
enum class RobustLoss { None, Huber, Cauchy };
constexpr std::array<std::string_view, 3> enum_names(RobustLoss) { return {"none", "huber", "cauchy"}; }

enum class FitStatus { Converged, IterationLimit, EvaluationLimit, Cancelled, Failed };
constexpr std::array<std::string_view, 5> enum_names(FitStatus) {
  return {"converged", "iteration_limit", "evaluation_limit", "cancelled", "failed"};
}

struct LeastSquaresOptions {
  int max_iterations = 50;
  int max_evaluations = 5000;  ///< residual evaluations, the Jacobians' included
  RobustLoss loss = RobustLoss::None;
  double loss_scale = 1;       ///< a: residuals (in standard deviations) beyond it count less
  double finite_difference_step = 1e-5; ///< forward differences, relative to each variable's start
  /// Relative change of the cost, and step on the scaled variables, that end the fit: residuals
  /// from an ODE solved to a relative tolerance of 1e-6 carry noise of that order, so a fit
  /// asked for more than that wanders in it.
  double function_tolerance = 1e-7;
  double parameter_tolerance = 1e-6;
  int threads = 1;
  const parallel::CancelToken* cancel = nullptr; ///< once set, the fit ends with the best point so far
  /// After each iteration: its number, the cost, the step's length (scaled variables) and the
  /// best point so far (the variables' units).
  std::function<void(int iteration, double cost, double step, const std::vector<double>& best)> progress;
};

struct LeastSquaresResult {
  FitStatus status = FitStatus::Failed;
  std::string message;           ///< the solver's own words
  std::vector<double> x;         ///< best point, in the variables' units
  std::vector<double> residuals; ///< at x
  double cost = 0;               ///< 1/2 sum r^2 at x (without the robust loss)
  double initial_cost = 0;
  int iterations = 0;
  int evaluations = 0;
  /// d r / d x at x (central differences), residuals x variables, in the variables' units.
  Eigen::MatrixXd jacobian;
  double wall_s = 0;
};

LeastSquaresResult fit_least_squares(LeastSquaresProblem& problem, const LeastSquaresOptions& options);

/// The Gauss-Newton covariance s^2 (J^T J)^-1 of a fit with m residuals and n variables, scaled
/// by the residual variance s^2 = 2 cost / (m - n), and what makes it untrustworthy.
struct FitCovariance {
  Eigen::MatrixXd covariance;  ///< in the variables' units squared
  Eigen::VectorXd standard_error;
  Eigen::MatrixXd correlation;
  double residual_variance = 0;
  /// Largest over smallest singular value of J scaled by the standard errors' own scale; inf
  /// when J^T J is singular (a variable has no effect, or two act as one).
  double condition_number = 0;
  bool singular = false;
  /// The combination of variables the residuals see least (the smallest singular vector of the
  /// column-normalised J), normalised.
  Eigen::VectorXd weakest_direction;
};
FitCovariance fit_covariance(const LeastSquaresResult& fit);

/// The solver's name and version, for provenance.
std::string least_squares_version();

} // namespace syncopt::optim
