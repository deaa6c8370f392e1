#pragma once
// `optimise --transmission`: every synchroniser side at once over a drive cycle (docs/model.md
// section 17): each side's own geometry, each synchroniser's spline pitch diameter one variable,
// the objective the cycle-weighted mean (M46), every side's constraints; beside it each side
// optimised alone with its shared parts free, whose weighted sum is the lower bound that says
// what sharing and the package cost.

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "syncopt/commands/transmission_check.hpp"
#include "syncopt/design/gear_optimum.hpp"
#include "syncopt/design/transmission_problem.hpp"
#include "syncopt/optim/evaluation_log.hpp"

namespace syncopt::commands {

struct TransmissionOptimiseOptions {
  DutyOptions duty;                       ///< the drive cycle and its preselection rule
  std::vector<optim::Backend> backends = {optim::Backend::NLopt, optim::Backend::Ipopt}; ///< each solves the joint problem
  /// mean: each side over its cycle shifts, weighted (M46); design: its design shift, weighted;
  /// worst: the slowest of every side's cycle shifts (M49)
  design::Objective objective = design::Objective::Mean;
  int max_evaluations = 300;              ///< per solve, in design::kMinEvaluations..kMaxEvaluations
  int alignments = 8;                     ///< of the design objective, 1..design::kMaxAlignments
  /// Each side's cone counts to try alone (each in 1..3): the side keeps the best alone, and the
  /// joint problem takes it (a joint enumeration would be a product over the sides). Empty: the case's.
  std::vector<int> cone_counts;
  /// Ctrl-C (run.cancel): true keeps the finished solves and lists the others as unfinished
  /// (TransmissionOptimum::unfinished); false throws parallel::Cancelled.
  bool keep_finished = false;
  /// Every recorded evaluation of every solve, by its key (transmission_solve_key()), so an
  /// interrupted run can go on: `replay` answers the recorded points of each solve without
  /// evaluating them (every back end here is deterministic).
  std::function<void(const std::string& solve, const optim::Evaluation&)> recorded;
  const std::map<std::string, optim::EvaluationReplay>* replay = nullptr;

  std::optional<OptionsError> problem() const;
  bool IsValid(std::string* why) const { return is_valid(problem(), why); }
};

/// One joint solve, re-checked side by side.
struct TransmissionSolve {
  optim::Backend backend = optim::Backend::NLopt;
  optim::SolveResult result;
  double objective_s = 0;                       ///< (M46) at the answer; worst: the slowest side's re-checked worst point (M49)
  bool feasible = false;                        ///< every side's re-check
  std::vector<model::Case> designs;             ///< per side
  std::vector<constraints::GearAssessment> assessments; ///< per side, with its cycle points
  std::vector<double> side_objective_s;         ///< per side
  long side_evaluations = 0, side_evaluations_without_structure = 0, engagements = 0;
  std::vector<std::string> failing;             ///< the joint conditions violated at the answer, with their margins
};

/// The key of one solve in TransmissionOptimiseOptions::recorded and ::replay: a side alone
/// ("gear3_nlopt_alone", gear > 0; with a cone count tried, "gear3_nlopt_alone_cones2") or a
/// joint solve ("joint_ipopt", gear 0).
std::string transmission_solve_key(int gear, optim::Backend backend, int cones = 0);

struct TransmissionOptimumSide {
  int gear = 0;
  std::string synchroniser;
  double weight = 0;
  /// With its shared parts free (the first back end): the side's own transmission problem, so a
  /// bounded supply and piston are its own too; alone.finished false: interrupted. Its rounded
  /// and baseline fields are not filled (the lower bound needs the optimum alone).
  design::GearOptimum alone;
};

struct TransmissionOptimum {
  std::string source;
  design::Objective objective = design::Objective::Mean;
  std::vector<TransmissionOptimumSide> sides;
  bool cone_counts_enumerated = false;          ///< each side's count is its best alone of TransmissionOptimiseOptions::cone_counts
  std::vector<std::string> variable_names;      ///< of the joint problem
  /// The joint problem's actuator variables (M48), indices into variable_names and each solve's
  /// result.x, and their start (the case's values); empty where the case bounds no actuator.
  std::vector<int> actuator_variables;
  std::vector<double> actuator_start;
  std::vector<TransmissionSolve> solves;        ///< one per back end that finished
  std::vector<std::string> unfinished;          ///< the solves Ctrl-C stopped (keep_finished): "gear 3 alone", "ipopt joint"
  std::optional<double> lower_bound_s;          ///< sum of weight x alone (worst: the largest alone), where every side alone finished feasible
  int best = -1;                                ///< the feasible solve with the smallest objective
  /// The joint optimum over the lower bound: what sharing and the package cost.
  std::optional<double> cost_s() const;
  std::optional<double> cost_fraction() const;
  /// The back ends' objectives apart, relative to the smaller (both feasible).
  std::optional<double> agreement() const;
};

/// Counts the cycle, scopes every side to its cycle shifts (check_transmission's rule), optimises
/// each side alone, then all at once with each back end. run.progress counts the solves (the
/// sides alone, then the joint ones); throws OptionsError, cases::CaseError, parallel::Cancelled.
TransmissionOptimum optimise_transmission(const cases::CaseSet& set, const TransmissionOptimiseOptions& options,
                                          const RunControl& run = {});

} // namespace syncopt::commands
