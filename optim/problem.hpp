#pragma once
// An optimisation problem as the back ends see it: named, bounded, scaled continuous variables,
// one objective, inequality constraints written as margins c_i(x) >= 0 (each optionally with an
// analytic gradient). It knows nothing of what it models.

#include <string>
#include <vector>

namespace syncopt::optim {

struct Variable {
  std::string name;
  std::string unit;
  double lower = 0;
  double upper = 1;
  double start = 0.5;
};

/// Values at one point. `ok` false: the model could not evaluate it (the back ends treat it as
/// a failed point, never as a crash).
struct PointValues {
  double objective = 0;
  std::vector<double> constraints; ///< margins, >= 0 when satisfied
  bool ok = true;
  std::string error;
};

class Problem {
 public:
  virtual ~Problem() = default;
  virtual std::vector<Variable> variables() const = 0;
  virtual std::vector<std::string> constraint_names() const = 0;
  /// Objective and every constraint at x (in the variables' own units).
  virtual PointValues evaluate(const std::vector<double>& x) = 0;
  /// d c_i / d x at x, in the variables' units; false when there is none (the back end then
  /// differentiates numerically).
  virtual bool constraint_gradient(int /*i*/, const std::vector<double>& /*x*/, std::vector<double>& /*grad*/) {
    return false;
  }
  /// True when evaluate() may run on several threads at once with results that do not depend
  /// on it: the back ends then evaluate a finite difference's points together.
  virtual bool concurrent_evaluation() const { return false; }
};

} // namespace syncopt::optim
