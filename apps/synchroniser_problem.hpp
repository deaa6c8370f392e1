#pragma once
// The synchroniser design problem of model.md section 9 for one gear and one cone count, as an
// optim::Problem: variables cone angle, mean cone diameter, chamfer angle, chamfer pitch
// diameter (the case's bounds); objective the total engagement time of the design shift averaged
// over a fixed quadrature of tooth alignments (a failed alignment scores t_max); constraints the
// margins of constraints/ (closed-form ones with analytic gradients).

#include <atomic>
#include <memory>
#include <vector>

#include "constraints/assessment.hpp"
#include "model/drag_torque.hpp"
#include "optim/problem.hpp"

namespace syncopt::apps {

class SynchroniserProblem final : public optim::Problem {
 public:
  /// `base` gives everything but the four variables; `alignments` psi_0 points over one pitch.
  SynchroniserProblem(const model::Case& base, int cone_count, int alignments = 4);

  std::vector<optim::Variable> variables() const override;
  std::vector<std::string> constraint_names() const override;
  optim::PointValues evaluate(const std::vector<double>& x) override;
  bool constraint_gradient(int i, const std::vector<double>& x, std::vector<double>& grad) override;
  /// Each evaluation builds its own simulators over the shared, immutable drag tables.
  bool concurrent_evaluation() const override { return true; }

  model::Case design(const std::vector<double>& x) const; ///< x in deg, mm, deg, mm
  std::vector<double> start() const;                      ///< the case's design, inside the bounds
  int failed_alignments() const { return failed_alignments_; } ///< at the last evaluation
  const std::vector<model::DragMapPoint>& drag_map() const { return map_; }

 private:
  std::vector<constraints::ConstraintResult> closed_form(const model::Case& d) const;

  model::Case base_;
  int alignments_;
  std::vector<model::DragMapPoint> map_;
  std::unique_ptr<model::ShiftDrag> design_drag_, severe_drag_;
  std::atomic<int> failed_alignments_{0};
};

} // namespace syncopt::apps
