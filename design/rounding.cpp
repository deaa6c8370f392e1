#include "syncopt/design/rounding.hpp"

#include <algorithm>
#include <cmath>

#include "syncopt/optim/solve.hpp"

namespace syncopt::design {

RoundedDesign round_to_manufacturable(const SynchroniserProblem& problem, const std::vector<double>& x, const parallel::CancelToken* cancel,
                                      const std::function<void(int k, int n)>& corner_started) {
  const auto& table = model::design_variables();
  const std::vector<optim::Variable> variables = problem.variables();
  RoundedDesign best;
  bool have = false;
  // Every combination of the grid point below and above each variable (16), inside the bounds.
  for (int corner = 0; corner < (1 << kGeometryVariables); ++corner) {
    if (cancel) cancel->throw_if_cancelled(); // each point re-checks the whole scope: seconds on a large envelope
    if (corner_started) corner_started(corner + 1, 1 << kGeometryVariables);
    std::vector<double> candidate = x;
    for (int i = 0; i < kGeometryVariables; ++i) {
      const double step = table[static_cast<std::size_t>(i)].manufacturing_step;
      const double grid = (corner >> i & 1) ? std::ceil(x[i] / step - 1e-9) : std::floor(x[i] / step + 1e-9);
      // Printed as the grid value (0.01 * 665, not 6.6500000000000004): round to 12 digits.
      const double value = std::round(grid * step * 1e9) / 1e9;
      candidate[i] = std::clamp(value, variables[i].lower, variables[i].upper);
    }
    RoundedDesign r;
    r.x = candidate;
    r.evaluation = problem.evaluator().evaluate(problem.design(candidate));
    r.feasible = problem.evaluator().recheck(r.evaluation).feasible;
    if (!have || optim::better_than(r.feasible, r.evaluation.objective_s, best.feasible, best.evaluation.objective_s)) best = std::move(r), have = true;
  }
  return best;
}

} // namespace syncopt::design
