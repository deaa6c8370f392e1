#include "syncopt/optim/ipopt_backend.hpp"

#include "syncopt/common/text.hpp"
#include "syncopt/optim/recorder.hpp"

#include <mutex>

#include "IpIpoptApplication.hpp"
#include "IpSolveStatistics.hpp"
#include "IpTNLP.hpp"

namespace syncopt::optim {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// The scaled problem: u in [0, 1]^n, margins c(u) in [0, inf), dense Jacobian (analytic rows
// where the problem has them), objective gradient by forward differences (3.11 has no option
// for it), limited-memory Hessian.
class ScaledTnlp final : public Ipopt::TNLP {
 public:
  ScaledTnlp(Recorder& rec, std::vector<double> u0, int max_evaluations)
      : rec_(rec), u0_(std::move(u0)), max_evaluations_(static_cast<std::size_t>(max_evaluations)) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) override {
    n = rec_.n();
    m = rec_.m();
    nnz_jac_g = n * m;
    nnz_h_lag = 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    for (Index i = 0; i < n; ++i) x_l[i] = 0.0, x_u[i] = 1.0;
    for (Index j = 0; j < m; ++j) g_l[j] = 0.0, g_u[j] = 2e19;
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    if (init_x)
      for (Index i = 0; i < n; ++i) x[i] = u0_[i];
    return true;
  }
  bool eval_f(Index, const Number* u, bool, Number& f) override {
    return guard([&] {
      const PointValues& v = rec_.at(u);
      f = v.objective * rec_.objective_scale();
      return v.ok;
    });
  }
  bool eval_grad_f(Index n, const Number* u, bool, Number* grad) override {
    return guard([&] {
      if (!rec_.at(u).ok) return false;
      rec_.objective_gradient(u, grad);
      for (Index i = 0; i < n; ++i) grad[i] *= rec_.objective_scale();
      return true;
    });
  }
  bool eval_g(Index, const Number* u, bool, Index m, Number* g) override {
    return guard([&] {
      const PointValues& v = rec_.at(u);
      if (!v.ok) return false;
      for (Index j = 0; j < m; ++j) g[j] = v.constraints[j];
      return true;
    });
  }
  bool eval_jac_g(Index n, const Number* u, bool, Index m, Index, Index* rows, Index* cols, Number* values) override {
    if (!values) {
      for (Index j = 0, k = 0; j < m; ++j)
        for (Index i = 0; i < n; ++i, ++k) rows[k] = j, cols[k] = i;
      return true;
    }
    return guard([&] {
      if (!rec_.at(u).ok) return false;
      for (Index j = 0; j < m; ++j) rec_.constraint_gradient(j, u, values + j * n);
      return true;
    });
  }
  // The evaluation budget, which Ipopt 3.11 cannot count (max_iter counts iterations, each of
  // which costs a point, its n forward differences and any line-search trials): the solve stops
  // after the iteration that leaves no room for another iteration's n + 1 evaluations.
  bool intermediate_callback(Ipopt::AlgorithmMode, Index, Number, Number, Number, Number, Number, Number, Number, Number, Index,
                             const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    const std::size_t used = rec_.start_evaluations();
    stopped_for_budget_ = used + static_cast<std::size_t>(rec_.n()) + 1 > max_evaluations_;
    return !stopped_for_budget_;
  }
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* u, const Number*, const Number*, Index m,
                         const Number*, const Number* lambda, Number, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    u_.assign(u, u + n);
    lambda_.assign(lambda, lambda + m);
  }

  Ipopt::SolverReturn status_ = Ipopt::INTERNAL_ERROR;
  std::vector<double> u_, lambda_;
  bool stopped_for_budget_ = false;

 private:
  // No exception crosses into Ipopt: it is stored and the evaluation reported failed.
  template <typename F>
  bool guard(F&& f) {
    try {
      return f();
    } catch (...) {
      if (!rec_.error) rec_.error = std::current_exception();
      return false;
    }
  }
  Recorder& rec_;
  std::vector<double> u0_;
  std::size_t max_evaluations_; // the start's budget
};

std::mutex& ipopt_mutex() {
  static std::mutex m;
  return m;
}

BackendOutcome ipopt_solve(Recorder& rec, const SolverOptions& options, const std::vector<double>& u0) {
  std::lock_guard<std::mutex> lock(ipopt_mutex());
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->RethrowNonIpoptException(true);
  auto opts = app->Options();
  bool ok = opts->SetStringValue("hessian_approximation", "limited-memory");
  ok = opts->SetStringValue("sb", "yes") && ok;
  ok = opts->SetIntegerValue("print_level", 0) && ok;
  ok = opts->SetNumericValue("tol", options.relative_tolerance) && ok;
  ok = opts->SetNumericValue("acceptable_tol", 10 * options.relative_tolerance) && ok;
  // The objective's forward-difference gradient carries the integrator's noise (about 1e-6 of
  // the objective), so near the optimum the scaled optimality error stalls between tol and
  // acceptable_tol. Five iterations there in a row end the search (the default 15 spent most
  // of the evaluations on dct6 chasing that noise; the optima moved by under 1e-6 relative).
  ok = opts->SetIntegerValue("acceptable_iter", 5) && ok;
  // Every iteration evaluates at least once: the budget bounds the iterations (the callback
  // above ends the solve within it).
  ok = opts->SetIntegerValue("max_iter", std::max(1, options.max_evaluations)) && ok;
  ok = opts->SetNumericValue("max_cpu_time", options.max_cpu_s) && ok;
  ok = opts->SetStringValue("mu_strategy", "adaptive") && ok;
  ok = opts->SetNumericValue("bound_relax_factor", 0.0) && ok; // stay inside the box the model accepts
  BackendOutcome out;
  if (!ok || app->Initialize("") != Ipopt::Solve_Succeeded) { // "": no stray ipopt.opt file
    out.status = SolveStatus::Failed;
    out.message = "Ipopt rejected its options";
    out.u = u0;
    return out;
  }
  Ipopt::SmartPtr<ScaledTnlp> nlp = new ScaledTnlp(rec, u0, options.max_evaluations);
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(nlp));
  if (rec.error) std::rethrow_exception(rec.error);
  out.u = nlp->u_.empty() ? u0 : nlp->u_;
  out.multipliers = nlp->lambda_;
  switch (status) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level: out.status = SolveStatus::Converged; break;
    case Ipopt::User_Requested_Stop: // the evaluation budget (intermediate_callback)
    case Ipopt::Maximum_Iterations_Exceeded:
    case Ipopt::Maximum_CpuTime_Exceeded: out.status = SolveStatus::IterationLimit; break;
    case Ipopt::Infeasible_Problem_Detected: out.status = SolveStatus::Infeasible; break;
    default: out.status = SolveStatus::Failed;
  }
  out.message = "Ipopt status " + std::to_string(static_cast<int>(status)) + ", " +
                (Ipopt::IsValid(app->Statistics()) ? std::to_string(app->Statistics()->IterationCount()) : std::string("?")) + " iterations";
  if (status == Ipopt::Maximum_CpuTime_Exceeded) // a limit of its own, not the evaluation budget: say which
    out.message += "; its CPU-time limit of " + common::readable_number(options.max_cpu_s) + " s ended it";
  return out;
}

std::string ipopt_version() { return "Ipopt 3.11 (MUMPS)"; }

} // namespace

BackendInfo describe_ipopt() {
  BackendCapabilities can;
  can.uses_gradients = true;
  can.multipliers = true;
  return {Backend::Ipopt, "ipopt", "Ipopt: interior point with MUMPS, gradients, constraint multipliers", can, {}, ipopt_solve, ipopt_version};
}

} // namespace syncopt::optim
