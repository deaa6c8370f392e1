#pragma once
// The gear workflow of `optimise`: for each gear and back end, solve (over the cone counts
// asked for), re-check the optimum with the evaluator it was found with, and round it to the
// manufacturing grid. The options are typed and checked here; the CLI and Python only parse
// the user's words into them (options_from_words).

#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "syncopt/design/rounding.hpp"
#include "syncopt/design/synchroniser_problem.hpp"
#include "syncopt/optim/evaluation_log.hpp"
#include "syncopt/optim/solve.hpp"
#include "syncopt/parallel/cancellation.hpp"

namespace syncopt::design {

/// The accepted ranges of OptimiseOptions.
inline constexpr int kMaxStarts = 100, kMaxAlignments = 64, kMinEvaluations = 10, kMaxEvaluations = 100000;

struct OptimiseOptions {
  std::vector<optim::Backend> backends;       ///< each solves every gear; empty: every back end of the table
  std::string algorithm;                      ///< the NLopt solves' (a back end's algorithms, optim/backend.hpp); empty: each its default
  std::vector<int> cone_counts;               ///< each tried, the better kept; empty: the case's
  int starts = 1;                             ///< the case's design, then seeded draws
  unsigned seed = 1;
  int alignments = 8;                         ///< of the design objective (the case default of constraints.check_alignments)
  int max_evaluations = 300;                  ///< per start
  Objective objective = Objective::Design;
  const parallel::CancelToken* cancel = nullptr; ///< once set, the solves end with parallel::Cancelled
  /// On cancellation, optimise_gears returns the finished jobs and the others marked unfinished
  /// (GearOptimum::finished) instead of throwing parallel::Cancelled.
  bool keep_finished = false;
  /// Every recorded evaluation of every solve, if given: its solve's key (solve_key()) and the
  /// evaluation, from the solving threads; kept by an interrupted run to resume it.
  std::function<void(const std::string& solve, const optim::Evaluation&)> recorded;
  /// Evaluations an earlier run recorded, by solve key: each solve replays its own.
  const std::map<std::string, optim::EvaluationReplay>* replay = nullptr;

  /// True when every option is in its range; else false with `error` naming the first that is not.
  bool IsValid(std::string* error) const;
};

/// The user's words for the options (the CLI's --solver, --algorithm, --cones, --objective and the
/// Python module's arguments), the numbers left at their defaults; throws std::invalid_argument
/// naming the first word not accepted and the accepted ones.
OptimiseOptions options_from_words(std::string_view solver, std::string_view algorithm, std::string_view cones, std::string_view objective);

/// --solver's words: every back end's name, and "both" (each of them).
std::vector<std::string> solver_words();

/// The key of one solve (a gear, a back end, a cone count) in OptimiseOptions::recorded and
/// ::replay: "gear4_nlopt_cones1".
std::string solve_key(int gear, optim::Backend backend, int cones);

struct GearOptimum {
  int gear = 0;
  /// False: interrupted before its solves ended; only gear, backend and evaluations are set.
  bool finished = true;
  optim::Backend backend = optim::Backend::NLopt;
  int cone_count = 1;
  optim::SolveResult result;
  std::vector<std::string> names;        ///< of the constraints, as result's margins
  std::vector<optim::Variable> variables;
  model::Case design;
  double baseline_objective_s = 0;       ///< the case's own design, same objective
  /// The case's own design re-checked over the same scope as the optimum (the design shift's
  /// alignments, or the case's envelope for mean and worst), and the conditions it fails there
  /// with their margins ("thermal_24 -38.9 %"): check's scope is narrower, and where the two
  /// differ this says which condition does.
  bool baseline_feasible = false;
  std::vector<std::string> baseline_failing;
  int evaluations = 0;
  double wall_s = 0;
  bool recheck_feasible = false;         ///< the verdict: the re-check's, not the solver's
  Objective objective = Objective::Design;
  DesignEvaluation evaluation;           ///< of the optimum, as the re-check saw it
  RoundedDesign rounded;                 ///< on the manufacturing grid, re-checked
  model::Case rounded_design;
  int failed_alignments() const;
  /// Constraints whose margin is (nearly) used up, and variables at a bound, in words.
  std::vector<std::string> active_constraints() const;
};

/// One gear with one back end over `cone_counts`, re-checked and rounded.
/// `o`'s recorded and replay, if given, are passed to each cone count's solve under its key.
/// `options.cancel` is looked at between the steps after the solves too (the re-check and each
/// grid point of the rounding, each an evaluation of the whole scope); `finishing(what)`, if
/// given, is told which of those steps begins.
GearOptimum optimise_gear(const model::Case& c, optim::Backend backend, const optim::SolverOptions& options,
                          const std::vector<int>& cone_counts, Objective objective, int alignments, const OptimiseOptions* o = nullptr,
                          const std::function<void(const std::string& what)>& finishing = {});

/// What optimise_gears tells while it works, if given: a job starting, a job's progress (every
/// 0.25 s: evaluations, best feasible objective or NaN), a job done. Called under one lock.
struct OptimiseProgress {
  std::function<void(int gear, optim::Backend)> started;
  std::function<void(int gear, optim::Backend, int evaluations, double best_feasible_s)> working;
  std::function<void(const GearOptimum&)> done;
  /// After a job's solves: the step of its re-check and rounding that begins ("re-checking the optimum").
  std::function<void(int gear, optim::Backend, const std::string& what)> finishing;
};

/// Every gear with every back end of `o`, jobs on `threads` workers (threads inside each job for
/// its finite differences), in gear-major order. Throws std::invalid_argument for options that
/// are not valid or an envelope objective on a gear without an envelope.
std::vector<GearOptimum> optimise_gears(const std::vector<const model::Case*>& gears, const OptimiseOptions& o, int threads,
                                        const OptimiseProgress& progress = {});

} // namespace syncopt::design
