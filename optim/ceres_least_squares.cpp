// The one adapter to Ceres Solver 2.1: no other file includes a Ceres header. Levenberg-Marquardt
// with bounds on variables scaled by their starting magnitude; the Jacobian by forward
// differences, its columns on the thread pool; the final Jacobian by central differences.

#include "syncopt/optim/least_squares.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

#include <ceres/ceres.h>
#include <ceres/version.h>

#include "syncopt/parallel/work_pool.hpp"

namespace syncopt::optim {
namespace {

// x = u * scale: u near 1 at the start, so one step and one tolerance fit every variable.
struct Scaling {
  std::vector<double> scale, lower_u, upper_u;
  explicit Scaling(const std::vector<Variable>& vars) {
    for (const Variable& v : vars) {
      double s = std::abs(v.start);
      if (!(s > 0)) s = std::isfinite(v.upper - v.lower) && v.upper > v.lower ? v.upper - v.lower : 1.0;
      scale.push_back(s);
      lower_u.push_back(v.lower / s);
      upper_u.push_back(v.upper / s);
    }
  }
  std::vector<double> x_of(const double* u) const {
    std::vector<double> x(scale.size());
    for (std::size_t j = 0; j < x.size(); ++j) x[j] = u[j] * scale[j];
    return x;
  }
};

class Residuals final : public ceres::CostFunction {
 public:
  Residuals(LeastSquaresProblem& p, const Scaling& s, const LeastSquaresOptions& o) : problem_(p), scaling_(s), options_(o) {
    set_num_residuals(p.residual_count());
    mutable_parameter_block_sizes()->push_back(static_cast<int>(s.scale.size()));
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const double* u = parameters[0];
    const int m = num_residuals();
    const int n = static_cast<int>(scaling_.scale.size());
    std::vector<double> r0;
    if (!at(u, r0)) return false;
    std::copy(r0.begin(), r0.end(), residuals);
    if (jacobians == nullptr || jacobians[0] == nullptr) return true;
    std::vector<std::vector<double>> columns(n);
    std::vector<double> steps(n);
    std::vector<char> ok(n, 0);
    const int threads = problem_.concurrent_evaluation() ? options_.threads : 1;
    parallel::run_parallel(static_cast<std::size_t>(n), threads, [&](std::size_t j) {
      std::vector<double> up(u, u + n);
      double h = options_.finite_difference_step * std::max(1.0, std::abs(u[j]));
      if (up[j] + h > scaling_.upper_u[j]) h = -h; // stay inside the bounds
      up[j] += h;
      steps[j] = h;
      ok[j] = at(up.data(), columns[j]) ? 1 : 0;
    });
    for (int j = 0; j < n; ++j) {
      if (!ok[j]) return false;
      for (int i = 0; i < m; ++i) jacobians[0][i * n + j] = (columns[j][i] - r0[i]) / steps[j];
    }
    return true;
  }

  int evaluations() const { return evaluations_.load(); }

  bool at(const double* u, std::vector<double>& r) const {
    ++evaluations_;
    std::string error;
    r.assign(static_cast<std::size_t>(num_residuals()), 0.0);
    if (!problem_.residuals(scaling_.x_of(u), r, error)) return false;
    return std::all_of(r.begin(), r.end(), [](double v) { return std::isfinite(v); });
  }

 private:
  LeastSquaresProblem& problem_;
  const Scaling& scaling_;
  const LeastSquaresOptions& options_;
  mutable std::atomic<int> evaluations_{0};
};

class Monitor final : public ceres::IterationCallback {
 public:
  Monitor(const Residuals& r, const LeastSquaresOptions& o, const Scaling& scaling, const std::vector<double>& u)
      : residuals_(r), options_(o), scaling_(scaling), u_(u) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    if (options_.progress) options_.progress(s.iteration, s.cost, s.step_norm, scaling_.x_of(u_.data()));
    if (options_.cancel != nullptr && options_.cancel->cancelled()) {
      stopped = FitStatus::Cancelled;
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY; // keeps the best point so far
    }
    if (residuals_.evaluations() >= options_.max_evaluations) {
      stopped = FitStatus::EvaluationLimit;
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    }
    return ceres::SOLVER_CONTINUE;
  }
  FitStatus stopped = FitStatus::Converged;

 private:
  const Residuals& residuals_;
  const LeastSquaresOptions& options_;
  const Scaling& scaling_;
  const std::vector<double>& u_; // the parameter block: the last accepted point at each callback
};

// d r / d x by central differences (one-sided at a bound), in the variables' units.
Eigen::MatrixXd central_jacobian(const Residuals& cost, const Scaling& s, const std::vector<double>& u, int threads, double step,
                                 bool& ok) {
  const int n = static_cast<int>(u.size());
  const int m = cost.num_residuals();
  Eigen::MatrixXd j(m, n);
  std::vector<char> good(n, 0);
  parallel::run_parallel(static_cast<std::size_t>(n), threads, [&](std::size_t k) {
    const double h = step * std::max(1.0, std::abs(u[k]));
    std::vector<double> lo = u, hi = u;
    hi[k] = std::min(u[k] + h, s.upper_u[k]);
    lo[k] = std::max(u[k] - h, s.lower_u[k]);
    std::vector<double> r_hi, r_lo;
    if (!cost.at(hi.data(), r_hi) || !cost.at(lo.data(), r_lo) || !(hi[k] > lo[k])) return;
    for (int i = 0; i < m; ++i) j(i, static_cast<Eigen::Index>(k)) = (r_hi[i] - r_lo[i]) / ((hi[k] - lo[k]) * s.scale[k]);
    good[k] = 1;
  });
  ok = std::all_of(good.begin(), good.end(), [](char g) { return g != 0; });
  return j;
}

} // namespace

LeastSquaresResult fit_least_squares(LeastSquaresProblem& problem, const LeastSquaresOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<Variable> vars = problem.variables();
  const Scaling scaling(vars);
  const int n = static_cast<int>(vars.size());
  std::vector<double> u(n);
  for (int j = 0; j < n; ++j) u[j] = vars[j].start / scaling.scale[j];

  auto* cost = new Residuals(problem, scaling, options); // owned by the ceres::Problem
  ceres::LossFunction* loss = nullptr;
  if (options.loss == RobustLoss::Huber) loss = new ceres::HuberLoss(options.loss_scale);
  if (options.loss == RobustLoss::Cauchy) loss = new ceres::CauchyLoss(options.loss_scale);
  ceres::Problem ceres_problem;
  ceres_problem.AddResidualBlock(cost, loss, u.data());
  for (int j = 0; j < n; ++j) {
    ceres_problem.SetParameterLowerBound(u.data(), j, scaling.lower_u[j]);
    ceres_problem.SetParameterUpperBound(u.data(), j, scaling.upper_u[j]);
  }
  Monitor monitor(*cost, options, scaling, u);
  ceres::Solver::Options so;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = options.max_iterations;
  so.function_tolerance = options.function_tolerance;
  so.parameter_tolerance = options.parameter_tolerance;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  so.callbacks.push_back(&monitor);
  so.update_state_every_iteration = true; // the callback's best point

  LeastSquaresResult result;
  std::vector<double> r_start;
  if (!cost->at(u.data(), r_start)) {
    result.message = "the residuals cannot be evaluated at the start";
    result.x = scaling.x_of(u.data());
    return result;
  }
  ceres::Solver::Summary summary;
  ceres::Solve(so, &ceres_problem, &summary);

  result.message = summary.message;
  result.iterations = static_cast<int>(summary.iterations.size()) - 1; // iteration 0 is the start
  switch (summary.termination_type) {
    case ceres::CONVERGENCE: result.status = FitStatus::Converged; break;
    case ceres::USER_SUCCESS: result.status = monitor.stopped; break;
    case ceres::NO_CONVERGENCE: result.status = FitStatus::IterationLimit; break;
    default: result.status = FitStatus::Failed; break;
  }
  result.x = scaling.x_of(u.data());
  bool ok = cost->at(u.data(), result.residuals);
  if (ok) {
    const int threads = problem.concurrent_evaluation() ? options.threads : 1;
    result.jacobian = central_jacobian(*cost, scaling, u, threads, std::sqrt(options.finite_difference_step) * 0.1, ok);
    if (!ok) result.message += "; the Jacobian at the answer could not be evaluated (a bound or a failed point)";
  } else {
    result.status = FitStatus::Failed;
    result.message += "; the residuals at the answer could not be evaluated";
  }
  auto half_sum_of_squares = [](const std::vector<double>& r) {
    double s = 0;
    for (double v : r) s += v * v;
    return 0.5 * s;
  };
  result.cost = half_sum_of_squares(result.residuals);
  result.initial_cost = half_sum_of_squares(r_start);
  result.evaluations = cost->evaluations();
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

FitCovariance fit_covariance(const LeastSquaresResult& fit) {
  FitCovariance out;
  const Eigen::MatrixXd& j = fit.jacobian;
  const Eigen::Index m = j.rows(), n = j.cols();
  const double inf = std::numeric_limits<double>::infinity();
  out.covariance = Eigen::MatrixXd::Constant(n, n, inf);
  out.standard_error = Eigen::VectorXd::Constant(n, inf);
  // Unknown until the covariance is: NaN off the diagonal (a singular fit says nothing of how its
  // values move together; the identity would read as "uncorrelated").
  out.correlation = Eigen::MatrixXd::Constant(n, n, std::numeric_limits<double>::quiet_NaN());
  out.correlation.diagonal().setOnes();
  if (n == 0 || m <= n) {
    out.singular = true;
    out.condition_number = inf;
    return out;
  }
  out.residual_variance = 2 * fit.cost / static_cast<double>(m - n);
  // Columns normalised first, so that the condition number speaks of the residuals' sight of
  // each variable, not of the variables' units.
  Eigen::VectorXd norms = j.colwise().norm().transpose();
  for (Eigen::Index k = 0; k < n; ++k)
    if (!(norms(k) > 0)) norms(k) = 1;
  const Eigen::MatrixXd js = j * norms.cwiseInverse().asDiagonal();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(js, Eigen::ComputeThinV);
  const Eigen::VectorXd sv = svd.singularValues();
  out.condition_number = sv(n - 1) > 0 ? sv(0) / sv(n - 1) : inf;
  out.singular = !(out.condition_number < 1e8) || j.colwise().norm().minCoeff() == 0;
  if (out.singular) {
    out.weakest_direction = svd.matrixV().col(n - 1);
    return out;
  }
  const Eigen::MatrixXd v = svd.matrixV();
  const Eigen::MatrixXd inv_scaled = v * sv.cwiseProduct(sv).cwiseInverse().asDiagonal() * v.transpose();
  out.covariance = out.residual_variance * norms.cwiseInverse().asDiagonal() * inv_scaled * norms.cwiseInverse().asDiagonal();
  out.standard_error = out.covariance.diagonal().cwiseSqrt();
  for (Eigen::Index a = 0; a < n; ++a)
    for (Eigen::Index b = 0; b < n; ++b) out.correlation(a, b) = out.covariance(a, b) / (out.standard_error(a) * out.standard_error(b));
  // The direction of weakest sight is worth naming even when the fit is regular: a correlation
  // above 0.95 names the same pair.
  out.weakest_direction = v.col(n - 1);
  return out;
}

std::string least_squares_version() { return std::string("Ceres Solver ") + CERES_VERSION_STRING; }

} // namespace syncopt::optim
