#pragma once
// Solving a Problem: one interface over the NLopt and Ipopt back ends, multi-start from a seeded
// set of starts, every evaluation recorded, the answer picked from the record and re-checked.

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "syncopt/common/enum_names.hpp"
#include "syncopt/optim/problem.hpp"
#include "syncopt/parallel/cancellation.hpp"

namespace syncopt::optim {

enum class Backend { NLopt, Ipopt };
enum class SolveStatus { Converged, IterationLimit, Infeasible, Failed };
constexpr std::array<std::string_view, 4> enum_names(SolveStatus) { return {"converged", "iteration_limit", "infeasible", "failed"}; }

/// Lower-case names, as options and outputs spell them ("nlopt", "iteration_limit"): a back
/// end's from its table (backend.hpp), the others' from enum_names (common/enum_names.hpp).
std::string_view name_of(Backend b);
using common::name_of;
std::optional<Backend> parse_backend(std::string_view name);

struct Evaluation;
class EvaluationReplay; // optim/evaluation_log.hpp

struct SolverOptions {
  Backend backend = Backend::NLopt;
  /// One of the back end's algorithms (BackendInfo::algorithms), empty: its default (the first).
  /// solve() refuses any other name (common::InputError "algorithm"), a name given to a back end
  /// that has no choice of algorithm included.
  std::string algorithm;
  int starts = 1;                  ///< the first start is each variable's `start`, the rest seeded uniform draws
  unsigned seed = 1;
  int max_evaluations = 400;       ///< per start
  double relative_tolerance = 1e-4;///< on the scaled variables
  double feasibility_tolerance = 0;    ///< a margin above -this counts as satisfied (0: the answer passes the constraint modules exactly)
  double finite_difference_step = 1e-3; ///< on the scaled variables in [0, 1]
  int threads = 1; ///< points of one finite difference evaluated at once (Problem::concurrent_evaluation); any count gives the same result
  /// Ipopt's limit on its process CPU time (every thread's; Ipopt 3.11 has no wall-time limit),
  /// per start, beside the evaluation budget that bounds every back end. Positive and finite.
  double max_cpu_s = 60;
  /// Checked before each evaluation: once set, the solve ends by throwing parallel::Cancelled.
  const parallel::CancelToken* cancel = nullptr;
  /// After each recorded evaluation, if given: evaluations so far (all starts) and the best
  /// feasible objective so far (NaN: none yet). Called from the solving thread.
  std::function<void(int evaluations, double best_feasible_objective)> progress;
  /// After each recorded evaluation, if given: the evaluation (an interrupted solve's record is
  /// kept this way, to be replayed). Called from the solving thread, in the record's order.
  std::function<void(const Evaluation&)> recorded;
  /// Values recorded by an earlier run of the same solve (optim/evaluation_log.hpp): a point
  /// found there is answered from it instead of evaluated.
  const EvaluationReplay* replay = nullptr;
};

/// One evaluation as recorded.
struct Evaluation {
  int start = 0;
  std::vector<double> x;
  PointValues values;
  bool feasible = false;
};

struct SolveResult {
  SolveStatus status = SolveStatus::Failed;
  std::string message;  ///< the back end's own words
  std::vector<double> x;
  PointValues values;   ///< re-evaluated at x
  bool feasible = false;
  /// Constraint multipliers (Ipopt), else empty: d objective* / d (the margin a constraint must
  /// keep), in the objective's unit per unit margin; >= 0 (near 0 for an inactive constraint).
  std::vector<double> multipliers;
  int evaluations = 0;
  double wall_s = 0;
  std::vector<Evaluation> record;
};

SolveResult solve(Problem& problem, const SolverOptions& options);

/// The one order of answers: a feasible one beats an infeasible one, then the lower objective.
inline bool better_than(bool feasible, double objective, bool best_feasible, double best_objective) {
  return (feasible && !best_feasible) || (feasible == best_feasible && objective < best_objective);
}

/// The library versions, for provenance.
std::string backend_versions();

} // namespace syncopt::optim
