#include "syncopt/design/gear_optimum.hpp"
#include "syncopt/common/input_error.hpp"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "syncopt/common/text.hpp"
#include "syncopt/design/nearest_fix.hpp"
#include "syncopt/optim/backend.hpp"
#include "syncopt/parallel/work_pool.hpp"

namespace syncopt::design {
namespace {

std::vector<std::string> algorithm_words();
bool algorithm_offered(const OptimiseOptions& o);

} // namespace

bool OptimiseOptions::IsValid(std::string* error) const {
  auto within = [&](const char* name, int value, int low, int high) {
    if (value >= low && value <= high) return true;
    if (error) *error = std::string(name) + " " + std::to_string(value) + " is outside [" + std::to_string(low) + ", " + std::to_string(high) + "]";
    return false;
  };
  for (int n : cone_counts)
    if (!within("cones", n, 1, 3)) return false;
  if (!algorithm_offered(*this)) {
    if (error) *error = "algorithm '" + algorithm + "' is not one of the solvers' " + common::quoted_list(algorithm_words());
    return false;
  }
  return within("starts", starts, 1, kMaxStarts) && within("alignments", alignments, 1, kMaxAlignments) &&
         within("max_evaluations", max_evaluations, kMinEvaluations, kMaxEvaluations);
}

namespace {

std::vector<std::string> algorithm_words() {
  std::vector<std::string> out = {""}; // the default
  for (const optim::BackendInfo& b : optim::backends())
    for (std::string_view a : b.algorithms) out.emplace_back(a);
  return out;
}

bool algorithm_offered(const OptimiseOptions& o) {
  for (const optim::BackendInfo& b : optim::backends())
    if ((o.backends.empty() || std::find(o.backends.begin(), o.backends.end(), b.id) != o.backends.end()) &&
        optim::offers_algorithm(b, o.algorithm))
      return true;
  return false;
}

} // namespace

std::vector<std::string> solver_words() {
  std::vector<std::string> out = optim::backend_names();
  out.emplace_back("both");
  return out;
}

OptimiseOptions options_from_words(std::string_view solver, std::string_view algorithm, std::string_view cones, std::string_view objective) {
  auto refuse = [](const char* name, std::string_view word, const std::vector<std::string>& accepted) {
    throw common::InputError(name, "not one of " + common::quoted_list(accepted), "'" + std::string(word) + "'");
  };
  OptimiseOptions o;
  for (const optim::BackendInfo& b : optim::backends())
    if (solver == "both" || solver == b.name) o.backends.push_back(b.id);
  if (o.backends.empty()) refuse("solver", solver, solver_words());
  o.algorithm = std::string(algorithm);
  if (!algorithm_offered(o)) {
    std::vector<std::string> offered = {""}; // the default
    for (const optim::Backend id : o.backends)
      for (std::string_view a : optim::info_of(id).algorithms) offered.emplace_back(a);
    if (offered.size() == 1)
      throw common::InputError("algorithm", std::string(optim::info_of(o.backends.front()).name) + " has no choice of algorithm",
                               "'" + std::string(algorithm) + "'");
    refuse("algorithm", algorithm, offered);
  }
  if (cones == "auto") o.cone_counts = {1, 2, 3};
  else if (cones == "1" || cones == "2" || cones == "3") o.cone_counts = {cones[0] - '0'};
  else if (!cones.empty()) refuse("cones", cones, {"", "1", "2", "3", "auto"});
  if (objective != "design" && objective != "mean" && objective != "worst") refuse("objective", objective, {"design", "mean", "worst"});
  o.objective = choice_from<Objective>("objective", std::string(objective));
  return o;
}

int GearOptimum::failed_alignments() const {
  int n = 0;
  for (const auto& p : evaluation.points) n += p.failed_alignments;
  return n;
}

std::vector<std::string> GearOptimum::active_constraints() const {
  std::vector<std::string> active;
  for (std::size_t i = 0; i < names.size(); ++i) {
    // Active: the margin is (nearly) used up. Ipopt's multipliers are reported beside it in the
    // JSON; an interior-point method leaves small positive ones on inactive constraints too.
    if (std::abs(result.values.constraints[i]) < 2e-3) active.push_back(names[i]);
  }
  for (std::size_t i = 0; i < variables.size(); ++i) {
    const optim::Variable& v = variables[i];
    const double span = v.upper - v.lower;
    if (result.x[i] - v.lower < 1e-3 * span) active.push_back(v.name + " at its lower bound");
    if (v.upper - result.x[i] < 1e-3 * span) active.push_back(v.name + " at its upper bound");
  }
  return active;
}

std::string solve_key(int gear, optim::Backend backend, int cones) {
  return "gear" + std::to_string(gear) + "_" + std::string(optim::name_of(backend)) + "_cones" + std::to_string(cones);
}

namespace {

// The conditions an assessment fails, each with its margin ("thermal_24 -38.9 %"), and a design
// shift that does not engage or too many failing alignments in check's words.
std::vector<std::string> failing_with_margins(const constraints::GearAssessment& a) {
  std::vector<std::string> out;
  for (const constraints::ConstraintResult& r : a.constraints)
    if (!r.satisfied()) {
      std::ostringstream one;
      one << r.name << " " << std::showpos << std::fixed << std::setprecision(1) << r.margin * 100 << " %";
      if (r.worst) one << " at " << r.worst->what;
      out.push_back(one.str());
    }
  for (const std::string& f : failing_checks(a))
    if (f.rfind("simulation: ", 0) == 0 || f.rfind("alignments: ", 0) == 0) out.push_back(f);
  return out;
}

} // namespace

GearOptimum optimise_gear(const model::Case& c, optim::Backend backend, const optim::SolverOptions& base_options,
                          const std::vector<int>& cone_counts, Objective objective, int alignments, const OptimiseOptions* o,
                          const std::function<void(const std::string& what)>& finishing) {
  const auto step = [&](const std::string& what) {
    if (base_options.cancel) base_options.cancel->throw_if_cancelled();
    if (finishing) finishing(what);
  };
  GearOptimum best;
  best.gear = c.gear.number;
  best.backend = backend;
  best.objective = objective;
  bool have = false, have_baseline = false;
  std::unique_ptr<SynchroniserProblem> kept;
  for (int n : cone_counts) {
    auto problem = std::make_unique<SynchroniserProblem>(c, n, objective, alignments);
    if (n == c.cone.count) {
      step("checking the case's design");
      best.baseline_objective_s = problem->start_evaluation().objective_s, have_baseline = true;
      const constraints::GearAssessment a = problem->evaluator().recheck(problem->start_evaluation());
      best.baseline_feasible = a.feasible;
      best.baseline_failing = failing_with_margins(a);
    }
    optim::SolverOptions options = base_options;
    options.backend = backend;
    const std::string key = solve_key(c.gear.number, backend, n);
    if (o && o->recorded) options.recorded = [&](const optim::Evaluation& e) { o->recorded(key, e); };
    if (o && o->replay)
      if (const auto it = o->replay->find(key); it != o->replay->end()) options.replay = &it->second;
    optim::SolveResult r = optim::solve(*problem, options);
    best.evaluations += r.evaluations;
    best.wall_s += r.wall_s;
    if (!have || optim::better_than(r.feasible, r.values.objective, best.result.feasible, best.result.values.objective)) {
      best.cone_count = n;
      best.result = r;
      best.names = problem->constraint_names();
      best.variables = problem->variables();
      best.design = problem->design(r.x);
      kept = std::move(problem);
      have = true;
    }
  }
  if (!have_baseline) { // the case's own cone count was not among those solved
    step("checking the case's design");
    const DesignEvaluator own(c, objective, alignments);
    const DesignEvaluation e = own.evaluate(c);
    best.baseline_objective_s = e.objective_s;
    const constraints::GearAssessment a = own.recheck(e);
    best.baseline_feasible = a.feasible;
    best.baseline_failing = failing_with_margins(a);
  }
  // Re-check the optimum (never trust a solver's own report): every constraint as reported, over the full drag
  // map, with the same engagements the optimiser evaluated.
  step("re-checking the optimum");
  best.evaluation = kept->evaluator().evaluate(best.design);
  best.recheck_feasible = kept->evaluator().recheck(best.evaluation).feasible;
  best.rounded = round_to_manufacturable(*kept, best.result.x, base_options.cancel, [&](int k, int n) {
    if (finishing) finishing("rounding to the manufacturing grid, point " + std::to_string(k) + " of " + std::to_string(n));
  });
  best.rounded_design = kept->design(best.rounded.x);
  return best;
}

std::vector<GearOptimum> optimise_gears(const std::vector<const model::Case*>& gears, const OptimiseOptions& o, int threads,
                                        const OptimiseProgress& progress) {
  std::string error;
  if (!o.IsValid(&error)) throw common::InputError("", error);
  if (o.objective != Objective::Design)
    for (const model::Case* c : gears)
      if (envelope_points(*c).empty())
        throw common::InputError("objective",
                                 "gear " + std::to_string(c->gear.number) +
                                     " has no operating envelope; give the case an [envelope] (envelope.engine_speeds_rpm, "
                                     "envelope.oil_temps_c) or use the objective design",
                                 std::string(name_of(o.objective)));
  std::vector<optim::Backend> backends = o.backends;
  if (backends.empty())
    for (const optim::BackendInfo& b : optim::backends()) backends.push_back(b.id);
  optim::SolverOptions base;
  base.starts = o.starts;
  base.seed = o.seed;
  base.max_evaluations = o.max_evaluations;
  base.threads = threads; // a finite difference's points, inside each job
  base.cancel = o.cancel;
  struct Job {
    const model::Case* c;
    optim::Backend backend;
  };
  std::vector<Job> jobs;
  for (const model::Case* c : gears)
    for (const optim::Backend b : backends) jobs.push_back({c, b});
  std::vector<GearOptimum> results(jobs.size());
  std::mutex lock;
  parallel::run_parallel(jobs.size(), threads, [&](std::size_t i) {
    const Job& job = jobs[i];
    if (progress.started) {
      std::lock_guard<std::mutex> hold(lock);
      progress.started(job.c->gear.number, job.backend);
    }
    optim::SolverOptions job_options = base;
    // The algorithm goes to the back ends that offer it (`--solver both --algorithm slsqp`: NLopt's).
    if (!o.algorithm.empty() && !optim::info_of(job.backend).algorithms.empty()) job_options.algorithm = o.algorithm;
    if (progress.working) {
      auto last = std::chrono::steady_clock::now();
      job_options.progress = [&, last](int evaluations, double best_s) mutable {
        const auto now = std::chrono::steady_clock::now();
        if (now - last < std::chrono::milliseconds(250)) return;
        last = now;
        std::lock_guard<std::mutex> hold(lock);
        progress.working(job.c->gear.number, job.backend, evaluations, best_s);
      };
    }
    const std::vector<int> counts = o.cone_counts.empty() ? std::vector<int>{job.c->cone.count} : o.cone_counts;
    try {
      if (o.cancel) o.cancel->throw_if_cancelled();
      std::function<void(const std::string&)> finishing;
      if (progress.finishing)
        finishing = [&](const std::string& what) {
          std::lock_guard<std::mutex> hold(lock);
          progress.finishing(job.c->gear.number, job.backend, what);
        };
      results[i] = optimise_gear(*job.c, job.backend, job_options, counts, o.objective, o.alignments, &o, finishing);
    } catch (const parallel::Cancelled&) {
      if (!o.keep_finished) throw;
      results[i].gear = job.c->gear.number;
      results[i].backend = job.backend;
      results[i].finished = false;
      return;
    }
    if (progress.done) {
      std::lock_guard<std::mutex> hold(lock);
      progress.done(results[i]);
    }
  });
  return results;
}

} // namespace syncopt::design
