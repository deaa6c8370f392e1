#pragma once
// The synchroniser design problem of model.md section 9 for one gear and one cone count, as an
// optim::Problem. Variables: cone angle, mean cone diameter, chamfer angle, chamfer pitch
// diameter (the case's bounds), and for the worst-case objective an epigraph variable t (ms).
// Objective: the evaluator's (design shift, envelope mean) or t. Constraints: the registry's
// optimiser conditions (closed-form ones with analytic gradients), one engagement condition per
// operating point, for an envelope one thermal condition per point, and for the worst case
// t >= each point's time.

#include <optional>
#include <vector>

#include "syncopt/design/evaluation.hpp"
#include "syncopt/design/variables.hpp"
#include "syncopt/optim/problem.hpp"

namespace syncopt::design {

class SynchroniserProblem final : public optim::Problem {
 public:
  SynchroniserProblem(const model::Case& base, int cone_count, Objective objective, int design_alignments = 8);

  std::vector<optim::Variable> variables() const override;
  std::vector<std::string> constraint_names() const override;
  optim::PointValues evaluate(const std::vector<double>& x) override;
  bool constraint_gradient(int i, const std::vector<double>& x, std::vector<double>& grad) override;
  /// Each evaluation builds its own simulators over the evaluator's immutable drag tables.
  bool concurrent_evaluation() const override { return true; }

  /// The objective and margins of an evaluation of design(x) (what evaluate() returns).
  optim::PointValues values_of(const DesignEvaluation& e, const std::vector<double>& x) const;
  model::Case design(const std::vector<double>& x) const; ///< the geometry of x (the epigraph variable ignored)
  std::vector<double> start() const;                      ///< the case's design, inside the bounds
  /// The gradient of closed-form condition i (the registry's first conditions) of the design
  /// `d` over the geometry variables (kGeometryVariables, the table's units); false where the
  /// condition has none (a simulated one, or an engagement condition).
  bool closed_form_gradient(int i, const model::Case& d, std::vector<double>& grad) const;
  /// Condition i's margin of `d` without simulating; nullopt where it needs the simulations.
  std::optional<double> closed_form_margin(int i, const model::Case& d) const;
  /// Every registry condition asked to hold `margin` (a fraction) above zero, on top of the case's
  /// own required margins (a fix's --fix-margin); 0 by default.
  void require_margin(double margin) { extra_margin_ = margin; }
  const DesignEvaluator& evaluator() const { return evaluator_; }
  const DesignEvaluation& start_evaluation() const { return start_; }

 private:
  model::Case base_;
  DesignEvaluator evaluator_;
  DesignEvaluation start_;
  double extra_margin_ = 0;
};

} // namespace syncopt::design
