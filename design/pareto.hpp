#pragma once
// Trade-offs (issue 11, section 3): the front of the engagement time (the chosen objective)
// against a second measure, by the epsilon-constraint method. The two ends are single-objective
// optima (fastest; smallest measure); between them the time is minimised with the measure held
// below evenly spaced levels, each solve warm-started from its neighbour. Dominated points are
// dropped, the knee is marked, every point re-checked.

#include <functional>
#include <string>
#include <vector>

#include "syncopt/design/synchroniser_problem.hpp"
#include "syncopt/optim/solve.hpp"

namespace syncopt::design {

/// friction_work: specific friction work of the severe shift (the design shift where the case
/// lists none), J/mm^2 (wear and thermal load); peak_force: the design shift's peak sleeve
/// force, N (actuator sizing, shift comfort); cone_diameter: the mean cone diameter, mm (package).
enum class Measure { FrictionWork, PeakForce, ConeDiameter };
constexpr std::array<std::string_view, 3> enum_names(Measure) { return {"friction_work", "peak_force", "cone_diameter"}; }
std::string measure_key(Measure m); ///< with its unit: "specific_friction_work_j_mm2", ...
std::string measure_words(Measure m); ///< an axis label: "specific friction work, severe shift [J/mm^2]", ...

/// The measure of an evaluated design.
double measure_of(const DesignEvaluation& e, Measure m);

struct FrontPoint {
  std::vector<double> x;    ///< the problem's variables
  model::Case design;
  double objective_s = 0;
  double measure = 0;       ///< in measure_key's unit
  double epsilon = 0;       ///< the level it was held below (the fastest end: none, +inf)
  bool feasible = false;    ///< re-checked
  optim::Backend backend = optim::Backend::NLopt; ///< which back end found it
  optim::SolveStatus status = optim::SolveStatus::Failed;
};

struct Front {
  Measure measure = Measure::FrictionWork;
  std::vector<FrontPoint> points; ///< non-dominated, fastest first (the measure falls along it)
  int knee = -1;                  ///< index into points
  int solves = 0, dominated = 0;  ///< solves run; points dropped as dominated or infeasible
  bool interrupted = false;       ///< cancelled (SolverOptions::cancel): the points solved before it
};

/// Whether the front trades one measure against the other: at least two points whose engagement
/// times and measures each spread by more than `relative_noise` of their largest (the solvers'
/// noise), decided from the points, not from how many there are.
bool has_trade_off(const Front& f, double relative_noise);

/// `points` levels from the fastest design's measure down to the smallest; `backends` each
/// solve every level and the better feasible answer is kept.
/// `progress(done, total)` after each solve, if given. Cancelled through options.cancel, the
/// front of the points solved so far, marked interrupted.
Front pareto_front(SynchroniserProblem& problem, Measure measure, int points, const std::vector<optim::Backend>& backends,
                   const optim::SolverOptions& options, const std::function<void(int, int)>& progress = {});

} // namespace syncopt::design
