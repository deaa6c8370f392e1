#include "syncopt/commands/pareto.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "syncopt/commands/option_rules.hpp"
#include "syncopt/common/enum_names.hpp"
#include "syncopt/design/gear_optimum.hpp"

namespace syncopt::commands {

std::optional<OptionsError> ParetoOptions::problem() const {
  if (points < 2 || points > 50) return OptionsError("points", std::to_string(points) + " is outside [2, 50]");
  if (auto p = alignments_problem(alignments)) return p;
  if (auto p = evaluations_problem(max_evaluations)) return p;
  return std::nullopt;
}

bool ParetoOptions::IsValid(std::string* why) const { return is_valid(problem(), why); }

ParetoResult pareto(const cases::CaseSet& set, const ParetoOptions& options, const RunControl& run) {
  if (const std::optional<OptionsError> p = options.problem()) throw *p;
  ParetoResult out;
  out.source = set.source;
  out.options = options;
  out.gear = &set.gear(options.gear.value_or(set.default_gear));
  design::SynchroniserProblem problem(*out.gear, out.gear->cone.count, options.objective, options.alignments);
  optim::SolverOptions solver;
  solver.max_evaluations = options.max_evaluations;
  solver.threads = run.threads;
  solver.cancel = run.cancel;
  const std::size_t solves = static_cast<std::size_t>(options.points) + 1;
  std::size_t done = 0;
  if (run.progress) {
    run.progress(0, solves, "");
    solver.progress = [&, objective = common::name_of(options.objective)](int evaluations, double best_s) {
      std::ostringstream note;
      note << "this solve: " << evaluations << " evaluations, best feasible " << objective << " time ";
      if (std::isnan(best_s)) note << "none yet";
      else note << std::fixed << std::setprecision(2) << best_s * 1e3 << " ms";
      run.progress(done, solves, note.str());
    };
  }
  const std::vector<optim::Backend> backends = options.backends.empty() ? std::vector<optim::Backend>{optim::Backend::NLopt} : options.backends;
  out.front = design::pareto_front(problem, options.measure, options.points, backends, solver, [&](int solved, int) {
    done = static_cast<std::size_t>(solved);
    if (run.progress) run.progress(done, solves, "");
  });
  out.baseline_s = problem.start_evaluation().objective_s;
  out.baseline_measure = design::measure_of(problem.start_evaluation(), options.measure);
  out.trade_off_tolerance = 10 * solver.relative_tolerance;
  return out;
}

} // namespace syncopt::commands
