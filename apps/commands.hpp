#pragma once
// One function per subcommand. Each returns an ExitCode and throws cases::CaseError for bad input.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "syncopt/parallel/cancellation.hpp"
#include "syncopt/apps/cli_common.hpp"
#include "syncopt/commands/check.hpp"
#include "syncopt/constraints/assessment.hpp"
#include "syncopt/design/gear_optimum.hpp"

namespace syncopt::apps {

/// `syncopt case check [FILE]`: validate and print the resolved case with units.
int run_case_check(const CommonOptions& options);
/// `syncopt case apply`: the changes (--set) written into the case file, its layout kept; --out
/// names the new file, --in-place changes FILE itself, neither previews the diff.
int run_case_apply(const CommonOptions& options, const std::string& file, bool in_place, const std::string& date, const std::string& from,
                   const std::string& pick);

/// `syncopt simulate`: one engagement of one gear. gear <= 0: the case's default gear;
/// alignment not given: the case's, else the ideal gap.
int run_simulate(const CommonOptions& options, int gear, std::optional<double> alignment_rad);

/// `syncopt dragmap`: peak opposing drag per gear, shift direction, engine speed, oil temperature.
/// gear_choice: "all" or a gear number; temperatures empty: the case's.
int run_dragmap(const CommonOptions& options, const std::string& gear_choice, const std::vector<double>& oil_temps_c,
                int speed_count);

/// `syncopt check`: every constraint of every selected gear, a verdict per gear and overall.
/// strict: exit 1 when anything is infeasible.
/// What check's fixes must hold, as the CLI reads it.
struct FixAsk {
  double margin_pct = 0;
  std::vector<commands::FixTolerance> tolerances;
  std::string xlsx; ///< --xlsx FILE: the check's tables as a workbook (empty: none)
};
/// `--tolerance KEY=+-D` (also `KEY=D`), each as given; a malformed one throws InputError naming --tolerance.
std::vector<commands::FixTolerance> fix_tolerances(const std::vector<std::string>& texts);
int run_check(const CommonOptions& options, const std::string& gear_choice, const std::vector<double>& oil_temps_c, bool strict,
              const FixAsk& ask = {});

/// `syncopt check --compare A B`: the two case files (each with the --set overrides) side by side
/// per selected gear: verdicts, engagement times, margins and their change, the keys that differ.
/// A and B from two files, or (b_sets given) B as the case A (--case, else the bundled default)
/// with `b_sets` on top of the run's --set.
int run_check_compare(const CommonOptions& options, const std::string& gear_choice, const std::vector<double>& oil_temps_c,
                      const std::string& a_path, const std::string& b_path, const std::vector<std::string>& b_sets = {});

/// `syncopt whatif --oil-temp C...`: every gear at other oil temperatures beside the nominal one.
int run_whatif(const CommonOptions& options, const std::string& gear_choice, const std::vector<double>& oil_temps_c);

/// `syncopt maps`: the dimensionless maps Pi_C and Pi_I with the design point, and Pi_D per gear.
int run_maps(const CommonOptions& options, int gear);

/// `duty`'s options as typed on the command line.
struct DutyCliOptions {
  std::string cycle;
  std::string counts;  ///< instead of a cycle: a logger's engagement counts
  double accelerating_m_s2 = 0.1, decelerating_m_s2 = 0.1; ///< duty::PreselectionRule's defaults
};
/// `syncopt duty`: a drive cycle's synchroniser engagements per gear and direction.
int run_duty(const CommonOptions& options, const DutyCliOptions& cli);
/// `syncopt life`: each gear's lining over a life of the cycle (or counts).
int run_life(const CommonOptions& options, const DutyCliOptions& cli, std::optional<double> distance_km);
/// `syncopt check --transmission --cycle FILE`: every synchroniser side over the cycle's shifts.
int run_check_transmission(const CommonOptions& options, const DutyCliOptions& cli, bool strict);

/// `optimise`'s options as typed on the command line; typed_options() reads them into the
/// library's (design/gear_optimum.hpp), which checks them.
struct OptimiseCliOptions {
  std::string gear = "all";
  std::string solver = "both";  ///< a back end's name or both
  std::string algorithm;        ///< NLopt's: cobyla (default), slsqp, isres
  std::string cones;            ///< "1", "2", "3", "auto"; empty: the case's
  int starts = 1;
  unsigned seed = 1;
  int alignments = 8; // the case default of constraints.check_alignments: the optimiser sees the pitch sample check does
  int max_evaluations = 300;
  std::string objective = "design"; ///< design, mean or worst (design/evaluation.hpp)
  const parallel::CancelToken* cancel = nullptr; ///< set from outside: the solves end with parallel::Cancelled
  bool progress = true; ///< the running solve on the progress line (evaluations, best feasible time)
  bool resume = false;  ///< go on from the evaluations an interrupted run kept in --out DIR
};

/// The library's options from the command line's words; throws std::invalid_argument naming a word not accepted.
design::OptimiseOptions typed_options(const OptimiseCliOptions& cli);

/// `syncopt optimise`: the fastest feasible geometry of each gear.
int run_optimise(const CommonOptions& options, const OptimiseCliOptions& optimise);
/// `syncopt optimise --transmission --cycle FILE`: every synchroniser side at once.
int run_optimise_transmission(const CommonOptions& options, const OptimiseCliOptions& optimise, const DutyCliOptions& cycle);

struct SensitivityOptions {
  std::string gear = "all";
  std::string objective = "design"; ///< design, mean or worst
  int alignments = 8; // the case default of constraints.check_alignments: the optimiser sees the pitch sample check does
  double relative_step = 1e-3;
};

/// `syncopt sensitivity`: derivatives and elasticities of the objective and every margin.
int run_sensitivity(const CommonOptions& options, const SensitivityOptions& sensitivity);

struct AssumptionsOptions {
  std::string gear = "all";
  double range_pct = 20;           ///< +- of each assumed value where no --range gives one
  std::vector<std::string> ranges; ///< KEY=LOW:HIGH, the key as the case file writes it
  int alignments = 8;              ///< of the design shift in the linear screen
};

/// `syncopt assumptions`: the assumed values that can change a gear's verdict, ranked.
int run_assumptions(const CommonOptions& options, const AssumptionsOptions& assumptions);

struct WindowCliOptions {
  std::string gear = "all";
  std::string vars = "cone.angle_deg,chamfer.angle_deg"; ///< X,Y: two design variables by case key or name
  int fine = 81;       ///< closed-form grid per side
  int coarse = 11;     ///< simulated grid per side
  bool markers = true; ///< search the plane's fastest and nearest feasible designs
};

/// `syncopt window`: each gear's design window in the plane of two design variables.
int run_window(const CommonOptions& options, const WindowCliOptions& window);

struct PricesOptions {
  std::string gear = "all";
  std::string objective = "design"; ///< design or mean
  int alignments = 8;
  int max_evaluations = 300;        ///< per solve
};

/// `syncopt prices`: what each active limit, bound and candidate parameter costs at each gear's optimum.
int run_prices(const CommonOptions& options, const PricesOptions& prices);

struct ParetoOptions {
  int gear = 0;                     ///< 0: the case's default gear
  std::string versus;               ///< friction_work, peak_force or cone_diameter
  int points = 10;
  std::string solver = "nlopt";     ///< nlopt, ipopt or both (the better per point)
  std::string objective = "design";
  int alignments = 8; // the case default of constraints.check_alignments: the optimiser sees the pitch sample check does
  int max_evaluations = 300;
};

/// `syncopt pareto`: the front of engagement time against a second measure.
int run_pareto(const CommonOptions& options, const ParetoOptions& pareto);

struct SweepOptions {
  std::string param;               ///< a case key path
  std::vector<std::string> values; ///< explicit values, or from/to/steps
  double from = 0, to = 0;
  int steps = 0;
  int gear = 0;                    ///< 0: the case's default gear
  std::string xlsx;                ///< --xlsx FILE: the sweep's table as a workbook (empty: none)
};

/// `syncopt sweep`: one case value varied, each value simulated.
int run_sweep(const CommonOptions& options, const SweepOptions& sweep);

struct StudyCliOptions {
  int gear = 0;                       ///< <= 0: the case's default gear
  std::uint64_t samples = 1000;
  std::uint64_t seed = 1;
  std::string sampling = "mc";        ///< mc, lhs, factorial
  std::vector<std::string> vary;      ///< KEY=DISTRIBUTION (study/sampling.hpp)
  std::optional<double> alignment_rad;///< fixed; else uniform over one pitch
  std::optional<std::uint64_t> sample;///< print this sample's case and stop
  bool resume = false;
  bool margins = false;               ///< each sample's design-only constraint margins too
};

/// `syncopt study`: Monte Carlo, Latin hypercube or full factorial over uncertain case keys,
/// one engagement per sample, rows streamed to DIR/study.csv, a summary on stdout.
int run_study(const CommonOptions& options, const StudyCliOptions& study);

struct CalibrateOptions {
  std::string manifest;          ///< --traces: the manifest of measured traces
  std::vector<std::string> fit;  ///< KEY[=LOW:HIGH], the key as the case file writes it
  std::string loss = "none";     ///< none, huber or cauchy
  double loss_scale = 3;         ///< in standard deviations
  int max_iterations = 50;
  int max_simulations = 5000;
};

/// `syncopt calibrate`: the case values that best reproduce measured engagements, with intervals.
int run_calibrate(const CommonOptions& options, const CalibrateOptions& calibrate);

/// `syncopt validate`: measured engagements against the case as it is, and the manifest's verdict.
int run_validate(const CommonOptions& options, const std::string& manifest);

} // namespace syncopt::apps
