#pragma once
// One design of one gear evaluated over the operating points its objective covers: the
// engagements (every tooth alignment at every point), the shifts the thermal constraint weighs
// and every constraint of the registry. The design problem the optimisers see and the re-check
// of their answers both call this, so they evaluate the same engagements.

#include <memory>
#include <string>
#include <vector>

#include "syncopt/constraints/assessment.hpp"
#include "syncopt/design/envelope.hpp"
#include "syncopt/model/drag_torque.hpp"

namespace syncopt::design {

/// design: the case's shift alone (today's objective); mean: the weighted mean engagement time
/// over the envelope; worst: its largest point.
enum class Objective { Design, Mean, Worst };
constexpr std::array<std::string_view, 3> enum_names(Objective) { return {"design", "mean", "worst"}; }


/// One operating point's engagements.
struct PointResult {
  EnvelopePoint point;
  double time_s = 0;          ///< mean total time over the engaged and bridged alignments (none: mean time of failure)
  double slowest_s = 0;       ///< slowest engaged alignment
  int engaged_alignments = 0;
  int failed_alignments = 0;
  int bridged_alignments = 0; ///< failed ones inside a band, timed from beside it (counted in time_s and slowest_s)
  /// Of the pitch: the widths of the failing bands its failed alignments fell in (each sought
  /// within its alignment's share of the pitch; constraints/alignment_bands.hpp).
  double failing_fraction = 0;
  double allowed_failing_fraction = 0; ///< constraints.max_failing_alignments_pct of the point's case
  /// A failure before the teeth meet (every alignment fails alike): how short the inequality
  /// that decided it is, -failure_margin capped to (0, 1]; 1 where none is given.
  std::optional<double> early_failure_depth;
  model::Outcome outcome = model::Outcome::Engaged; ///< engaged, or the first failed alignment's outcome
  constraints::ShiftEvidence evidence; ///< the engagement at the case's own alignment (thermal evidence)
  /// The engagement condition (M29) (docs/decisions.md, "Design and optimisation" items 14 and 19):
  /// minus the early failure's depth; else, where the failing share of the pitch exceeds the
  /// allowed one, -(share - allowed) / (1 - allowed); else (limit - slowest) / limit over the
  /// engaged alignments. Each failing branch varies continuously with the design.
  double margin() const;
};

struct DesignEvaluation {
  model::Case design;
  std::vector<PointResult> points;                // the objective's operating points
  std::vector<constraints::ShiftEvidence> shifts; ///< the design shift and the case's severe shift
  double objective_s = 0;                         ///< design: points[0]; mean: weighted mean; worst: largest point
  bool envelope = false;                          ///< the points are the envelope's (not the design shift)
  const PointResult& worst() const;               ///< the point with the largest time
  /// The thermal evidence: `shifts`, and for an envelope every point's engagement.
  std::vector<constraints::ShiftEvidence> all_shifts() const;
};

class DesignEvaluator {
 public:
  /// `design_alignments`: alignments of the design objective's shift (the envelope has its own).
  DesignEvaluator(const model::Case& base, Objective objective, int design_alignments = 8);
  ~DesignEvaluator();
  DesignEvaluator(const DesignEvaluator&) = delete;
  DesignEvaluator& operator=(const DesignEvaluator&) = delete;

  /// May run on several threads at once: each call builds its own simulators.
  DesignEvaluation evaluate(const model::Case& design) const;

  /// Every registry constraint as reported (geometry's bounds too) with the evaluation's shifts,
  /// and the engagement of every point: feasible when all hold.
  constraints::GearAssessment recheck(const DesignEvaluation& e) const;

  /// Whether this evaluator's drag tables, drag map and operating points hold for `c` as they do
  /// for its base (the drag, the operating point, the requirements, the envelope and the solver
  /// unchanged): else `c` needs an evaluator of its own.
  bool serves(const model::Case& c) const;

  Objective objective() const { return objective_; }
  const std::vector<EnvelopePoint>& points() const { return points_; }
  const std::vector<model::DragMapPoint>& drag_map() const { return map_; }

 private:
  PointResult run_point(const model::Case& design, std::size_t i) const;

  model::Case base_;
  Objective objective_;
  std::vector<EnvelopePoint> points_;
  std::vector<int> alignments_;                        ///< per point
  std::vector<const model::ShiftDrag*> point_drag_;    ///< per point, into drags_
  std::vector<std::unique_ptr<model::ShiftDrag>> drags_;
  std::unique_ptr<model::ShiftDrag> design_drag_, severe_drag_;
  std::vector<model::DragMapPoint> map_;
};

} // namespace syncopt::design
