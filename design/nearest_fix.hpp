#pragma once
// The smallest fix of a failing gear, by optimisation (issue 22, item 1; model.md (M30)): the feasible design
// nearest to the case's, distance measured in the design variables scaled by their bounds' spans,
// subject to every margin the optimiser sees (the registry's conditions over the evaluator's drag
// map and the design shift's engagement at its tooth alignments), re-checked as `check` would.
// First over every design variable, then each variable alone; feasible fixes ranked by distance.

#include <optional>
#include <string>
#include <vector>

#include "syncopt/constraints/assessment.hpp"
#include "syncopt/design/synchroniser_problem.hpp"
#include "syncopt/optim/solve.hpp"

namespace syncopt::design {

/// One changed design variable, in its unit.
struct FixChange {
  std::string key;  ///< case key, "chamfer.angle_deg"
  std::string unit;
  double from = 0, to = 0;
};

/// A drawing tolerance on one design variable: the part is made anywhere in value +- plus_minus.
struct DrawingTolerance {
  std::size_t variable = 0; ///< index into model::design_variables()
  double plus_minus = 0;    ///< in the variable's unit (deg, mm), > 0
};

/// What a fix must hold beyond the case's own requirements (issue 40 item 2; decisions "Design"
/// 27): every condition the optimiser sees (the registry's, with the case's required margins
/// already in them) at least `margin` above zero, at the design and at every corner of the
/// tolerances (2^k designs for k tolerances), each corner inside the variables' bounds.
struct FixRequirements {
  double margin = 0; ///< a fraction: 0.02 is 2 points on top of the case's required margins
  std::vector<DrawingTolerance> tolerances;
  bool any() const { return margin > 0 || !tolerances.empty(); }
  /// The corners of the tolerances about x (every design variable in its unit); none without tolerances.
  std::vector<std::vector<double>> corners(const std::vector<double>& x) const;
  /// "chamfer.angle_deg -0.25 deg, cone.angle_deg +0.1 deg": which corner `k` of corners() is.
  std::string corner_name(std::size_t k) const;
};

/// A fix's design at one corner of its tolerances, re-checked as `check` would.
struct ToleranceEnd {
  std::vector<double> x;
  constraints::GearAssessment recheck;
};

/// The smallest optimiser condition over an assessment's own evidence (the registry's conditions
/// the optimiser sees: a variable's own bounds are the search's box, not a margin).
constraints::ConstraintResult smallest_condition(const constraints::GearAssessment& a);

struct DesignFix {
  std::vector<std::string> free; ///< the variables the search could move
  std::vector<double> x;         ///< the fix, every design variable in its unit
  std::vector<FixChange> changes;///< those that moved (by half a manufacturing step or more)
  double distance = 0;           ///< sqrt(sum ((x - x0) / span)^2) over the variables
  bool feasible = false;         ///< the re-check's verdict
  constraints::GearAssessment recheck;
  FixRequirements asked;          ///< what the search was asked to hold (none: the case's margins alone)
  std::vector<ToleranceEnd> ends; ///< the corners of asked.tolerances, each re-checked
  /// Where something was asked: the smallest condition over the design and its ends, and where
  /// it is ("the design" or a corner's name).
  std::optional<constraints::ConstraintResult> smallest;
  std::string smallest_at;
  optim::SolveStatus status = optim::SolveStatus::Failed;
  int evaluations = 0;
};

/// The fixes of `c` (with its own cone count) over the drag map of its constraints.oil_temps_c:
/// over all variables, then, where that finds a feasible design, each alone (a variable alone
/// cannot reach what all together do not); the feasible ones first, nearest first; a "fix" that
/// changes nothing is dropped.
/// With `asked`, every fix holds it: feasible only where the design and each corner are, with
/// every condition at least asked.margin.
std::vector<DesignFix> smallest_fixes(const model::Case& c, int alignments, const optim::SolverOptions& options,
                                      const FixRequirements& asked = {});

/// The drag-map conditions that no design within the bounds can pass, proven in closed form:
/// sync_capacity's T_C,max = n_c mu_C P_IN A_S R_C / sin(alpha) is largest at the smallest cone
/// angle and the largest cone radius; block_out's and indexing's T_B,max = T_I,max =
/// k(beta) R_I (P_IN A_S - F_c) at the smallest chamfer angle (k falls with beta) and the largest
/// pitch radius; the drag map does not depend on the design. A condition still violated there
/// is violated over the whole box (the radius-ratio relation only shrinks it). Names, in the
/// registry's order; empty when the closed forms leave room.
std::vector<std::string> violated_over_bounds(const model::Case& c, const std::vector<model::DragMapPoint>& map);

/// The fixes `check` reports for a failing gear: smallest_fixes with a 200-evaluation search,
/// over the drag map that failed (the temperatures `oil_temps_k` where given, else the case's).
std::vector<DesignFix> check_fixes(const model::Case& c, const std::vector<double>& oil_temps_k, const FixRequirements& asked = {});

/// A gear's design at one oil temperature (`whatif`): assessed over that temperature's drag map
/// and, when it fails, the nearest feasible designs at that temperature.
struct TemperatureCheck {
  constraints::GearAssessment assessment;
  std::vector<DesignFix> fixes;
};
TemperatureCheck check_at_temperature(const model::Case& c, double oil_temp_k);

/// What the drag must give: a violated drag-map constraint's excess at its worst point, for a
/// gear no design in the bounds restores (cold oil) or as the size of the problem beside a fix.
struct DragRelief {
  std::string constraint;
  double drag_nm = 0, limit_nm = 0; ///< at the worst point; the reduction needed is their difference
  constraints::WorstPoint at;
  double reduction_nm() const { return drag_nm - limit_nm; }
};
std::vector<DragRelief> drag_relief(const constraints::GearAssessment& a);

/// The checks a gear fails: constraint names, and "simulation: <outcome>" for the design shift,
/// "alignments: <share> failing" for its tooth alignments.
std::vector<std::string> failing_checks(const constraints::GearAssessment& a);

/// The design problem of `base` over the variables in `free` alone (indices into its variables,
/// the others at the case's values): the nearest feasible design (`nearest`, the objective of
/// (M30)) or the fastest (the base's objective). Returns every variable of the answer.
std::vector<double> solve_over(SynchroniserProblem& base, const std::vector<std::size_t>& free, bool nearest,
                               const optim::SolverOptions& options, optim::SolveResult* result = nullptr,
                               const std::vector<double>& from = {}, ///< from: the start (every variable), else the case's design
                               const FixRequirements& asked = {});

/// The scaled distance of design x from the case's design (the fix's objective, squared root).
double scaled_distance(const SynchroniserProblem& problem, const std::vector<double>& x);

} // namespace syncopt::design
