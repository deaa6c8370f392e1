#include "syncopt/optim/solve.hpp"

#include <chrono>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

#include "syncopt/common/input_error.hpp"
#include "syncopt/common/text.hpp"
#include "syncopt/optim/backend.hpp"
#include "syncopt/optim/recorder.hpp"

namespace syncopt::optim {

std::string_view name_of(Backend b) { return info_of(b).name; }

std::optional<Backend> parse_backend(std::string_view name) {
  for (const BackendInfo& b : backends())
    if (name == b.name) return b.id;
  return std::nullopt;
}

SolveResult solve(Problem& problem, const SolverOptions& options) {
  if (!options.algorithm.empty() && !offers_algorithm(info_of(options.backend), options.algorithm)) {
    const BackendInfo& b = info_of(options.backend);
    throw common::InputError("algorithm",
                             b.algorithms.empty() ? std::string(b.name) + " has no choice of algorithm"
                                                  : "not one of " + std::string(b.name) + "'s " +
                                                        common::quoted_list(std::vector<std::string>(b.algorithms.begin(), b.algorithms.end())),
                             "'" + options.algorithm + "'");
  }
  if (!(options.max_cpu_s > 0 && std::isfinite(options.max_cpu_s)))
    throw std::invalid_argument("optim::SolverOptions::max_cpu_s must be positive and finite, not " + common::readable_number(options.max_cpu_s));
  const auto t0 = std::chrono::steady_clock::now();
  Recorder rec(problem, options);
  const std::vector<Variable> vars = problem.variables();
  std::vector<double> x0;
  for (const Variable& v : vars) x0.push_back(v.start);
  const std::vector<double> u_first = rec.scale(x0);

  // The objective is scaled by its value at the first start, so tolerances are relative.
  const PointValues& first = rec.at(u_first.data());
  if (first.ok && first.objective != 0) rec.set_objective_scale(1.0 / std::abs(first.objective));

  std::mt19937 rng(options.seed); // our own generator: starts depend on the seed alone
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  SolveResult result;
  std::vector<std::string> messages;
  for (int s = 0; s < std::max(1, options.starts); ++s) {
    std::vector<double> u0 = u_first;
    if (s > 0)
      for (double& u : u0) u = uniform(rng);
    rec.begin_start(s);
    SolverOptions per_start = options;
    per_start.seed = options.seed + static_cast<unsigned>(s);
    const BackendOutcome o = info_of(options.backend).solve(rec, per_start, u0);
    messages.push_back(o.message);
    if (s == 0 || o.status == SolveStatus::Converged) result.status = o.status;
    if (!o.multipliers.empty()) {
      // In the problem's units and sign: the optimum objective's rise per unit the constraint's
      // margin must rise (the back end saw the objective scaled, and writes L = f + lambda g).
      result.multipliers.clear();
      for (double lambda : o.multipliers) result.multipliers.push_back(-lambda / rec.objective_scale());
    }
  }
  // The answer is the best feasible point of the record (COBYLA may return its last point,
  // SLSQP an infeasible one), re-evaluated.
  const Evaluation* best = nullptr;
  for (const Evaluation& e : rec.record())
    if (e.feasible && (!best || e.values.objective < best->values.objective)) best = &e;
  if (!best) {
    for (const Evaluation& e : rec.record())
      if (e.values.ok && (!best || e.values.objective < best->values.objective)) best = &e;
    result.status = SolveStatus::Infeasible;
  }
  result.x = best ? best->x : x0;
  result.values = problem.evaluate(result.x);
  result.feasible = rec.feasible(result.values);
  if (!result.feasible && result.status != SolveStatus::Failed) result.status = SolveStatus::Infeasible;
  result.record = rec.record();
  result.evaluations = static_cast<int>(result.record.size());
  for (const std::string& m : messages) result.message += (result.message.empty() ? "" : "; ") + m;
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

std::string backend_versions() {
  std::string out;
  for (const BackendInfo& b : backends()) out += (out.empty() ? "" : ", ") + b.version();
  return out;
}

} // namespace syncopt::optim
