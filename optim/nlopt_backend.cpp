#include "syncopt/optim/nlopt_backend.hpp"
#include "syncopt/optim/recorder.hpp"

#include <algorithm>
#include <array>
#include <string_view>
#include <cmath>
#include <mutex>
#include <stdexcept>

#include <nlopt.hpp>

namespace syncopt::optim {
namespace {

// The algorithms this adapter offers, by the names its table row lists (SolverOptions::algorithm).
enum class NloptAlgorithm {
  Cobyla, ///< local, derivative-free
  Slsqp,  ///< local, finite-difference gradients
  Isres,  ///< global, polished by COBYLA
};
constexpr std::array<std::string_view, 3> kAlgorithmNames = {"cobyla", "slsqp", "isres"};

// solve() has refused a name not in kAlgorithmNames; empty is the first, COBYLA.
NloptAlgorithm algorithm_of(std::string_view name) {
  for (std::size_t i = 0; i < kAlgorithmNames.size(); ++i)
    if (name == kAlgorithmNames[i]) return static_cast<NloptAlgorithm>(i);
  return NloptAlgorithm::Cobyla;
}

// A start's evaluation budget as the record counts it: NLopt's maxeval counts objective calls,
// not the forward differences of a gradient (SLSQP spent n + 1 evaluations per call).
struct Budget {
  std::size_t max = 0; ///< evaluations allowed
  bool spent = false;
};

struct Context {
  Recorder* rec;
  int constraint = -1;
  Budget* budget = nullptr; ///< the objective's context only
};

// Callbacks never let an exception into NLopt: it is stored and the run forced to stop.
double objective(unsigned n, const double* u, double* grad, void* data) {
  auto* ctx = static_cast<Context*>(data);
  if (ctx->budget && ctx->rec->start_evaluations() + 1 + (grad ? n : 0) > ctx->budget->max) {
    ctx->budget->spent = true; // the point and its differences would pass the budget
    throw nlopt::forced_stop();
  }
  try {
    const PointValues& v = ctx->rec->at(u);
    if (!v.ok) return HUGE_VAL;
    if (grad) ctx->rec->objective_gradient(u, grad);
    (void)n;
    return v.objective * ctx->rec->objective_scale();
  } catch (...) {
    ctx->rec->error = std::current_exception();
    throw nlopt::forced_stop();
  }
}

// NLopt wants fc(x) <= 0: the negated margin.
double constraint(unsigned /*n*/, const double* u, double* grad, void* data) {
  auto* ctx = static_cast<Context*>(data);
  try {
    const PointValues& v = ctx->rec->at(u);
    if (!v.ok) return 1.0;
    if (grad) {
      ctx->rec->constraint_gradient(ctx->constraint, u, grad);
      for (int i = 0; i < ctx->rec->n(); ++i) grad[i] = -grad[i];
    }
    return -v.constraints.at(ctx->constraint);
  } catch (...) {
    ctx->rec->error = std::current_exception();
    throw nlopt::forced_stop();
  }
}

// MMA was tried and left out: with a finite-difference objective gradient it stalls on an
// active constraint (0.486 for 0.5 on the tests' quadratic), where SLSQP converges.
nlopt::algorithm local_algorithm(NloptAlgorithm a) { return a == NloptAlgorithm::Slsqp ? nlopt::LD_SLSQP : nlopt::LN_COBYLA; }

// ISRES draws from NLopt's process-wide generator: seed and run under one lock, so results do
// not depend on what other threads do.
std::mutex& global_rng_mutex() {
  static std::mutex m;
  return m;
}

BackendOutcome run(nlopt::opt& opt, Recorder& rec, std::vector<double> u, const Budget& budget) {
  BackendOutcome out;
  double f = 0;
  try {
    const nlopt::result r = opt.optimize(u, f);
    out.status = (r == nlopt::MAXEVAL_REACHED || r == nlopt::MAXTIME_REACHED) ? SolveStatus::IterationLimit : SolveStatus::Converged;
    out.message = std::string(opt.get_algorithm_name()) + ": result " + std::to_string(static_cast<int>(r));
  } catch (const nlopt::roundoff_limited&) {
    out.status = SolveStatus::Converged;
    out.message = "roundoff limited (x usable)";
  } catch (const nlopt::forced_stop&) {
    out.status = budget.spent ? SolveStatus::IterationLimit : SolveStatus::Failed;
    out.message = budget.spent ? "evaluation budget spent" : "forced stop";
  } catch (const std::exception& e) {
    out.status = SolveStatus::Failed;
    out.message = e.what();
  }
  if (rec.error) std::rethrow_exception(rec.error);
  out.u = u;
  return out;
}

// A constraint's tolerance only affects NLopt's stopping test ("considered feasible for judging
// whether to stop", NLopt 2.7.1's reference); feasibility of the answer is judged on the record.
void add_constraints(nlopt::opt& opt, std::vector<Context>& contexts, double tolerance) {
  for (Context& ctx : contexts) opt.add_inequality_constraint(constraint, &ctx, std::max(tolerance, 1e-8));
}

BackendOutcome nlopt_solve(Recorder& rec, const SolverOptions& options, const std::vector<double>& u0) {
  const unsigned n = static_cast<unsigned>(rec.n());
  std::vector<Context> contexts(rec.m(), Context{&rec});
  for (int i = 0; i < rec.m(); ++i) contexts[i].constraint = i;
  Budget budget{static_cast<std::size_t>(std::max(1, options.max_evaluations))};
  Context obj{&rec, -1, &budget};
  const std::vector<double> lo(n, 0.0), hi(n, 1.0);
  std::vector<double> start = u0;

  const NloptAlgorithm algorithm = algorithm_of(options.algorithm);
  if (algorithm == NloptAlgorithm::Isres) {
    std::lock_guard<std::mutex> lock(global_rng_mutex());
    nlopt::srand(options.seed);
    nlopt::opt global(nlopt::GN_ISRES, n);
    global.set_lower_bounds(lo);
    global.set_upper_bounds(hi);
    global.set_min_objective(objective, &obj);
    add_constraints(global, contexts, options.feasibility_tolerance);
    // The start's budget shared: four fifths to the global search, the rest to the polish.
    global.set_maxeval(std::max(1, 4 * options.max_evaluations / 5));
    global.set_population(20 * (n + 1));
    BackendOutcome g = run(global, rec, start, budget);
    if (g.status == SolveStatus::Failed || budget.spent) return g;
    start = g.u; // ISRES never converges on xtol: polish locally
  }
  nlopt::opt local(local_algorithm(algorithm), n);
  local.set_lower_bounds(lo);
  local.set_upper_bounds(hi);
  local.set_min_objective(objective, &obj);
  add_constraints(local, contexts, options.feasibility_tolerance);
  local.set_xtol_rel(options.relative_tolerance);
  local.set_maxeval(options.max_evaluations); // the budget above stops it first where differences count
  if (local.get_algorithm() == nlopt::LN_COBYLA) local.set_initial_step(0.1);
  return run(local, rec, start, budget);
}

std::string nlopt_version() {
  int major = 0, minor = 0, bugfix = 0;
  nlopt::version(major, minor, bugfix);
  return "NLopt " + std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(bugfix);
}

} // namespace

BackendInfo describe_nlopt() {
  BackendCapabilities can;
  can.uses_gradients = true; // SLSQP; COBYLA and ISRES ask for none
  return {Backend::NLopt, "nlopt", "NLopt: COBYLA (local, derivative-free), SLSQP (gradients), ISRES (global, polished by COBYLA)",
          can, {kAlgorithmNames.begin(), kAlgorithmNames.end()}, nlopt_solve, nlopt_version};
}

} // namespace syncopt::optim
