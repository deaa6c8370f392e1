// The syncopt command line. CLI11 lives in this file alone (it is slow to compile); each
// subcommand's work is a function in apps/commands.hpp.

#include <algorithm>
#include <functional>
#include <iostream>
#include <limits>

#include <CLI/CLI.hpp>

#include "syncopt/cases/number_text.hpp"
#include "syncopt/common/input_error.hpp"
#include "syncopt/common/text.hpp"
#include "syncopt/apps/commands.hpp"
#include "syncopt/commands/duty.hpp"
#include "syncopt/commands/life.hpp"
#include "syncopt/report/interrupt.hpp"
#include "syncopt/report/provenance.hpp"
#include "syncopt/parallel/work_pool.hpp"
#include "syncopt/parallel/threads.hpp"
#include "syncopt/study/sampling.hpp"

namespace {

using syncopt::apps::CommonOptions;

using syncopt::cases::NumberRule;

// CLI11's Range lets NaN through; these reject every non-finite or partial number.
CLI::Validator finite_in(NumberRule rule) {
  return CLI::Validator([rule](std::string& text) { return syncopt::cases::check_number("", text, rule); },
                        "NUMBER", "finite number");
}
CLI::Validator whole_in(std::uint64_t min, std::uint64_t max) {
  return CLI::Validator([min, max](std::string& text) { return syncopt::cases::check_whole_number("", text, min, max); },
                        "INTEGER", "whole number");
}
CLI::Validator finite_list_in(NumberRule rule) {
  return CLI::Validator([rule](std::string& text) { return syncopt::cases::check_number_list("", text, rule); },
                        "LIST", "comma-separated finite numbers");
}
std::vector<double> as_list(const std::string& text, NumberRule rule) {
  std::vector<double> values;
  if (!text.empty()) (void)syncopt::cases::check_number_list("", text, rule, &values); // validated by the parser
  return values;
}
constexpr NumberRule kOilTemps = syncopt::cases::kOilTemperatures;

// `--gear all|N`, the gear-choice option of every command over several gears.
void add_gear_choice(CLI::App* command, std::string& choice, const std::string& what) {
  command->add_option("--gear", choice, what)
      ->check(CLI::IsMember({"all", "1", "2", "3", "4", "5", "6", "7", "8", "9", "10"}))
      ->capture_default_str();
}

// An empty --case or --out would silently mean "the default" or "no files".
CLI::Validator non_empty_path() {
  return CLI::Validator([](std::string& text) { return text.empty() ? std::string("an empty path; give a file or directory name") : std::string(); },
                        "PATH", "non-empty path");
}

// --transmission and its input, --cycle or --counts (one of them: the library says so when
// neither is given), on a command whose `excluded` options (already added) mean nothing for the
// whole transmission.
void add_transmission_options(CLI::App* command, bool& flag, syncopt::apps::DutyCliOptions& input, const std::string& what,
                              const std::vector<std::string>& excluded) {
  CLI::Option* transmission = command->add_flag("--transmission", flag, what);
  CLI::Option* trace = command->add_option("--cycle", input.cycle, "with --transmission: the drive cycle's gear trace (as duty reads it)")
                           ->check(non_empty_path());
  CLI::Option* counts = command->add_option("--counts", input.counts, "with --transmission: engagement counts per km instead of a trace (as duty reads them)")
                            ->check(non_empty_path());
  trace->needs(transmission);
  counts->needs(transmission);
  trace->excludes(counts);
  for (const std::string& other : excluded) transmission->excludes(other);
}

// CLI11's answer in syncopt's words: help and version as CLI11 prints them; an error as every
// other error, "syncopt: error: ..." naming the option, and where to read the command's options.
int cli_error(CLI::App& app, const CLI::ParseError& e) {
  if (e.get_exit_code() == 0) return app.exit(e) == 0 ? syncopt::apps::kSuccess : syncopt::apps::kBadInput;
  std::string command = "syncopt";
  for (const CLI::App* at = &app; !at->get_subcommands().empty();) {
    at = at->get_subcommands().front();
    command += " " + at->get_name();
  }
  std::cerr << "syncopt: error: " << e.what() << "\n" << command << " --help lists its options\n";
  return syncopt::apps::kBadInput;
}

// A problem every gear of a transmission file shares (a shared key set once) is said once,
// with how many gears it applies to.
} // namespace

int main(int argc, char** argv) {
  syncopt::report::record_command_line(argc, argv);
  syncopt::report::install_interrupt_handling(); // before any thread starts
  CLI::App app{"syncopt: design optimisation of synchromesh synchronisers for wet dual clutch transmissions"};
  app.set_version_flag("--version", std::string("syncopt ") + SYNCOPT_VERSION);
  CommonOptions common;
  app.add_option("--case", common.case_path, "case file (TOML); default: the bundled cases/paper_4th_gear.toml")
      ->check(non_empty_path());
  app.add_option("--set", common.sets, "override a case value, key.path=value (repeatable)")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->expected(1);
  app.add_flag("--json", common.json, "print one JSON object on stdout");
  CLI::Option* verbose_flag = app.add_flag("--verbose", common.verbose, "with --out: list every file written (else one line says how many)");
  app.add_flag("--quiet", common.quiet, "no progress on stderr and no line for the files written (warnings and errors still)")->excludes(verbose_flag);
  common.threads = syncopt::parallel::default_threads();
  app.add_option("--threads", common.threads,
                 "workers for a batch's independent items: gears, sweep values, solvers (default: all cores; "
                 "results identical for any count)")
      ->check(CLI::Range(1, syncopt::parallel::kMaxThreads));
  app.add_option("--out", common.out_dir, "write result files into this directory")->check(non_empty_path());

  CLI::App* case_cmd = app.add_subcommand("case", "work with case files")->fallthrough()->require_subcommand(1);
  CLI::App* check_cmd = case_cmd->add_subcommand("check", "validate a case file and print it resolved, with units")->fallthrough();
  std::string check_file;
  check_cmd->add_option("FILE", check_file, "case file (default: --case, else the bundled default)");
  CLI::App* apply_cmd = case_cmd->add_subcommand("apply", "write --set changes into a case file, keeping its comments and layout; "
                                                          "--out NEW.toml writes a new file, --in-place changes FILE, neither previews the diff")
                            ->fallthrough();
  std::string apply_file, apply_date, apply_from, apply_pick;
  bool apply_in_place = false;
  apply_cmd->add_option("FILE", apply_file, "case file to change (default: --case)")->check(non_empty_path());
  apply_cmd->add_flag("--in-place", apply_in_place, "change FILE itself (written whole or not at all)");
  apply_cmd->add_option("--from", apply_from, "a result's JSON whose answer to write: check's fix, optimise's optimum, calibrate's fit (their --json or --out files)")
      ->check(non_empty_path());
  apply_cmd->add_option("--pick", apply_pick, "which answer of --from: check: nearest (default), all or one variable's case key (chamfer.angle_deg); optimise: best (default) or exact");
  apply_cmd->add_option("--date", apply_date, "the date in the notes of added lines, YYYY-MM-DD (default: today, UTC)")
      ->check(CLI::Validator([](std::string& s) { return s.empty() ? std::string("an empty date; give YYYY-MM-DD") : std::string(); }, "DATE"));

  CLI::App* simulate_cmd = app.add_subcommand("simulate", "simulate one engagement of one gear")->fallthrough();
  int gear = 0;
  double alignment_rad = syncopt::model::kNotGiven; // NaN only until CLI11 has parsed: see run_simulate below
  simulate_cmd->add_option("--gear", gear, "gear to engage (default: the case's default gear)")->check(CLI::Range(1, 10));
  simulate_cmd->add_option("--alignment", alignment_rad, "tooth alignment psi_0 at the start of phase 4 [rad]")
      ->check(finite_in(syncopt::cases::kAlignment));

  CLI::App* dragmap_cmd = app.add_subcommand("dragmap", "drag maps: peak opposing drag per gear, shift, speed, oil temperature")->fallthrough();
  std::string dragmap_gear = "all";
  std::string oil_temps_c_text;
  int speed_count = 50;
  add_gear_choice(dragmap_cmd, dragmap_gear, "gear to map, or all");
  dragmap_cmd->add_option("--oil-temp", oil_temps_c_text, "oil temperatures [degC], comma-separated (default: the case's)")
      ->check(finite_list_in(kOilTemps));
  dragmap_cmd->add_option("--speeds", speed_count, "engine speeds from idle to maximum")->check(CLI::Range(syncopt::cases::kMinMapSpeeds, syncopt::cases::kMaxMapSpeeds))->capture_default_str();

  CLI::App* check_gears_cmd = app.add_subcommand("check", "check every constraint of every gear; feasibility report")->fallthrough();
  std::string check_gear = "all";
  std::string check_temps_c_text;
  bool strict = false;
  add_gear_choice(check_gears_cmd, check_gear, "gear to check, or all");
  check_gears_cmd->add_option("--oil-temp", check_temps_c_text, "drag-map oil temperatures [degC], comma-separated (default: the case's constraints.oil_temps_c)")
      ->check(finite_list_in(kOilTemps));
  CLI::Option* strict_flag = check_gears_cmd->add_flag("--strict", strict, "exit 1 when anything is infeasible");
  double check_fix_margin_pct = 0;
  std::vector<std::string> check_tolerances;
  constexpr NumberRule kFixMarginPct{0, syncopt::commands::kMaxFixMarginPct, "%"};
  CLI::Option* fix_margin_option =
      check_gears_cmd->add_option("--fix-margin", check_fix_margin_pct, "a failing gear's fixes keep every condition PCT points above its required margin [%]")
          ->check(finite_in(kFixMarginPct));
  std::string check_xlsx;
  CLI::Option* xlsx_option =
      check_gears_cmd->add_option("--xlsx", check_xlsx, "also write the check's tables as an Excel workbook FILE (summary, margins, fixes, inputs, provenance)")
          ->check(non_empty_path());
  CLI::Option* tolerance_option =
      check_gears_cmd->add_option("--tolerance", check_tolerances, "KEY=+-D: a drawing tolerance the fixes hold at both ends, in the key's unit "
                                                                   "(chamfer.angle_deg=+-0.25; repeatable, one per design variable)")
          ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
          ->expected(1);
  std::vector<std::string> compare_paths, compare_sets;
  CLI::Option* compare_option =
      check_gears_cmd->add_option("--compare", compare_paths, "two case files A B: margins, times and keys side by side (instead of --case)")
          ->expected(2)
          ->check(non_empty_path())
          ->excludes(strict_flag);
  check_gears_cmd->add_option("--compare-set", compare_sets, "KEY=VALUE: compare the case (A) with itself under these changes (B), repeatable")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->expected(1)
      ->excludes(compare_option)
      ->excludes(strict_flag);
  syncopt::apps::DutyCliOptions transmission_cycle;
  bool transmission = false;
  add_transmission_options(check_gears_cmd, transmission, transmission_cycle,
                           "the whole transmission over a drive cycle (--cycle or --counts): each synchroniser side x oil temperature, the cycle-weighted mean",
                           {"--compare", "--compare-set", "--oil-temp", "--gear"});
  // The fixes' requirements are check's alone: the comparison and the transmission search none.
  for (CLI::Option* o : {fix_margin_option, tolerance_option, xlsx_option}) o->excludes("--compare")->excludes("--compare-set")->excludes("--transmission");

  CLI::App* whatif_cmd = app.add_subcommand("whatif", "every gear at other oil temperatures: what flips, what restores it")->fallthrough();
  std::string whatif_gear = "all";
  std::string whatif_temps_c_text;
  add_gear_choice(whatif_cmd, whatif_gear, "gear to study, or all");
  whatif_cmd->add_option("--oil-temp", whatif_temps_c_text, "oil temperatures [degC] beside the nominal one, comma-separated")
      ->required()
      ->check(finite_list_in(kOilTemps));

  CLI::App* maps_cmd = app.add_subcommand("maps", "dimensionless torque maps Pi_C, Pi_I (design point marked) and Pi_D")->fallthrough();
  int maps_gear = 0;
  maps_cmd->add_option("--gear", maps_gear, "gear whose design point is marked (default: the case's default gear)")->check(CLI::Range(1, 10));

  CLI::App* optimise_cmd = app.add_subcommand("optimise", "optimise each gear's cone and chamfer geometry (NLopt, Ipopt)")->fallthrough();
  syncopt::apps::OptimiseCliOptions optimise;
  add_gear_choice(optimise_cmd, optimise.gear, "gear to optimise, or all");
  optimise_cmd->add_option("--solver", optimise.solver, "back end")->transform(CLI::IsMember(syncopt::design::solver_words(), CLI::ignore_case))->capture_default_str();
  optimise_cmd->add_option("--algorithm", optimise.algorithm, "NLopt algorithm: cobyla (default), slsqp, isres (global, polished by COBYLA)")
      ->transform(CLI::IsMember(syncopt::apps::algorithm_choices(), CLI::ignore_case));
  optimise_cmd->add_option("--cones", optimise.cones, "number of cones: 1, 2, 3 or auto (each, best kept); default: the case's")
      ->check(CLI::IsMember({"1", "2", "3", "auto"}));
  optimise_cmd->add_option("--starts", optimise.starts, "starts: the case's design, then seeded draws")->check(CLI::Range(1, syncopt::design::kMaxStarts))->capture_default_str();
  optimise_cmd->add_option("--seed", optimise.seed, "seed of the starts and of ISRES")->capture_default_str();
  optimise_cmd->add_option("--objective", optimise.objective, "design: the case's shift; mean: the envelope's weighted mean time; worst: its largest")
      ->transform(CLI::IsMember({"design", "mean", "worst"}, CLI::ignore_case))->capture_default_str();
  optimise_cmd->add_option("--alignments", optimise.alignments, "tooth alignments averaged in the design objective (the envelope sets its own)")->check(CLI::Range(1, syncopt::design::kMaxAlignments))->capture_default_str();
  optimise_cmd->add_flag("--resume", optimise.resume, "go on from the evaluations an interrupted run kept in --out DIR");
  optimise_cmd->add_option("--max-evaluations", optimise.max_evaluations, "per start and cone count")->check(CLI::Range(syncopt::design::kMinEvaluations, syncopt::design::kMaxEvaluations))->capture_default_str();
  syncopt::apps::DutyCliOptions optimise_cycle;
  bool optimise_transmission = false;
  add_transmission_options(optimise_cmd, optimise_transmission, optimise_cycle,
                           "every synchroniser side at once over a drive cycle (--cycle or --counts): shared spline pitch diameters, the cycle-weighted mean",
                           {"--gear", "--starts", "--algorithm", "--seed"});

  CLI::App* sensitivity_cmd =
      app.add_subcommand("sensitivity", "derivatives and elasticities of the objective and every margin, ranked")->fallthrough();
  syncopt::apps::SensitivityOptions sensitivity;
  add_gear_choice(sensitivity_cmd, sensitivity.gear, "gear to study, or all");
  sensitivity_cmd->add_option("--objective", sensitivity.objective, "design, mean or worst (as optimise)")
      ->transform(CLI::IsMember({"design", "mean", "worst"}, CLI::ignore_case))->capture_default_str();
  sensitivity_cmd->add_option("--alignments", sensitivity.alignments, "tooth alignments of the design objective")->check(CLI::Range(1, 64))->capture_default_str();
  constexpr NumberRule kRelativeStep{1e-6, 0.05, ""};
  sensitivity_cmd->add_option("--step", sensitivity.relative_step, "difference step relative to each value")
      ->check(finite_in(kRelativeStep))->capture_default_str();

  CLI::App* assumptions_cmd =
      app.add_subcommand("assumptions", "which assumed values of the case can change a gear's verdict within a plausible range, ranked")
          ->fallthrough();
  syncopt::apps::AssumptionsOptions assumptions;
  add_gear_choice(assumptions_cmd, assumptions.gear, "gear to screen, or all");
  constexpr NumberRule kRangePct{0.1, 90, "%"};
  assumptions_cmd->add_option("--range-pct", assumptions.range_pct, "+- of each assumed value where no --range gives one [%]")
      ->check(finite_in(kRangePct))->capture_default_str();
  assumptions_cmd->add_option("--range", assumptions.ranges, "KEY=LOW:HIGH for one assumed value, in its file unit (repeatable)")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)->expected(1);
  assumptions_cmd->add_option("--alignments", assumptions.alignments, "tooth alignments of the design shift in the linear screen")
      ->check(CLI::Range(1, 64))->capture_default_str();

  CLI::App* window_cmd =
      app.add_subcommand("window", "each gear's design window: the zero-margin line of every condition in the plane of two design variables")
          ->fallthrough();
  syncopt::apps::WindowCliOptions window;
  add_gear_choice(window_cmd, window.gear, "gear, or all");
  window_cmd->add_option("--vars", window.vars, "the plane's two design variables X,Y (case keys or names)")->capture_default_str();
  window_cmd->add_option("--fine", window.fine, "grid points a side for the closed-form conditions")->check(CLI::Range(5, 401))->capture_default_str();
  window_cmd->add_option("--coarse", window.coarse, "grid points a side for the simulated conditions")->check(CLI::Range(3, 41))->capture_default_str();
  bool no_markers = false;
  window_cmd->add_flag("--no-search", no_markers, "leave out the searches for the plane's fastest and nearest feasible designs");

  CLI::App* prices_cmd =
      app.add_subcommand("prices", "what each active limit, bound and candidate change costs at each gear's optimum (Ipopt, checked by re-solving)")
          ->fallthrough();
  syncopt::apps::PricesOptions prices;
  add_gear_choice(prices_cmd, prices.gear, "gear, or all");
  prices_cmd->add_option("--objective", prices.objective, "design or mean (as optimise)")
      ->transform(CLI::IsMember({"design", "mean"}, CLI::ignore_case))->capture_default_str();
  prices_cmd->add_option("--alignments", prices.alignments, "tooth alignments of the design objective")->check(CLI::Range(1, 64))->capture_default_str();
  prices_cmd->add_option("--max-evaluations", prices.max_evaluations, "per solve")
      ->check(CLI::Range(syncopt::design::kMinEvaluations, syncopt::design::kMaxEvaluations))->capture_default_str();

  // --oil-temp on the design-space commands, as on check: the drag map's temperatures, which is
  // the case's constraints.oil_temps_c for this run (the loader checks it as every --set).
  std::string window_temps_c_text, prices_temps_c_text, assumptions_temps_c_text;
  for (auto [command, text] : {std::pair{window_cmd, &window_temps_c_text}, std::pair{prices_cmd, &prices_temps_c_text},
                               std::pair{assumptions_cmd, &assumptions_temps_c_text}})
    command->add_option("--oil-temp", *text, "drag-map oil temperatures [degC], comma-separated (default: the case's constraints.oil_temps_c)")
        ->check(finite_list_in(kOilTemps));
  auto with_temps = [&common](const std::string& text) {
    if (!text.empty()) common.sets.push_back("constraints.oil_temps_c=[" + text + "]");
  };

  CLI::App* pareto_cmd = app.add_subcommand("pareto", "trade-off front: engagement time against friction work, peak force or cone diameter")->fallthrough();
  syncopt::apps::ParetoOptions pareto;
  pareto_cmd->add_option("--gear", pareto.gear, "gear (default: the case's default gear)")->check(CLI::Range(1, 10));
  pareto_cmd->add_option("--versus", pareto.versus, "the second measure")
      ->required()
      ->transform(CLI::IsMember({"friction_work", "peak_force", "cone_diameter"}, CLI::ignore_case));
  pareto_cmd->add_option("--points", pareto.points, "points of the front, its two ends included")->check(CLI::Range(2, 50))->capture_default_str();
  pareto_cmd->add_option("--solver", pareto.solver, "back end (both: the better per point)")
      ->transform(CLI::IsMember(syncopt::design::solver_words(), CLI::ignore_case))->capture_default_str();
  pareto_cmd->add_option("--objective", pareto.objective, "design, mean or worst (as optimise)")
      ->transform(CLI::IsMember({"design", "mean", "worst"}, CLI::ignore_case))->capture_default_str();
  pareto_cmd->add_option("--alignments", pareto.alignments, "tooth alignments of the design objective")->check(CLI::Range(1, 64))->capture_default_str();
  pareto_cmd->add_option("--max-evaluations", pareto.max_evaluations, "per solve")->check(CLI::Range(10, 100000))->capture_default_str();

  CLI::App* sweep_cmd = app.add_subcommand("sweep", "parameter study: vary one case value, simulate each")->fallthrough();
  syncopt::apps::SweepOptions sweep;
  sweep_cmd->add_option("--param", sweep.param, "case key path to vary, e.g. cone.angle_deg")->required();
  std::string sweep_values_text;
  auto* values_opt = sweep_cmd->add_option("--values", sweep_values_text, "values, comma-separated")
                         ->check(CLI::Validator([](std::string& text) { return syncopt::cases::split_list("", text, nullptr); },
                                                "LIST", "comma-separated values"));
  constexpr NumberRule kAnyFinite{-1e300, 1e300, ""};
  auto* from_opt = sweep_cmd->add_option("--from", sweep.from, "first value")->check(finite_in(kAnyFinite));
  auto* to_opt = sweep_cmd->add_option("--to", sweep.to, "last value")->check(finite_in(kAnyFinite));
  auto* steps_opt = sweep_cmd->add_option("--steps", sweep.steps, "number of values from --from to --to")->check(CLI::Range(1, 1000));
  from_opt->needs(to_opt)->needs(steps_opt)->excludes(values_opt);
  to_opt->needs(from_opt);
  steps_opt->needs(from_opt);
  sweep_cmd->add_option("--gear", sweep.gear, "gear to simulate (default: the case's default gear)")->check(CLI::Range(1, 10));
  sweep_cmd->add_option("--xlsx", sweep.xlsx, "also write the sweep's table as an Excel workbook FILE")->check(non_empty_path());

  CLI::App* study_cmd =
      app.add_subcommand("study", "Monte Carlo or design of experiments over uncertain case values: which fraction of shifts fails, how, and what drives it")
          ->fallthrough();
  syncopt::apps::StudyCliOptions study;
  study_cmd->add_option("--gear", study.gear, "gear to study (default: the case's default gear)")->check(CLI::Range(1, 10));
  study_cmd->add_option("--samples", study.samples, "number of samples (a full factorial: every combination)")
      ->check(whole_in(1, syncopt::study::kMaxSamples))->capture_default_str();
  study_cmd->add_option("--seed", study.seed, "seed of the counter-based generator")
      ->check(whole_in(0, std::numeric_limits<std::uint64_t>::max()))->capture_default_str();
  study_cmd->add_option("--sampling", study.sampling, "mc (Monte Carlo), lhs (Latin hypercube) or factorial")
      ->transform(CLI::IsMember({"mc", "lhs", "factorial"}))->capture_default_str();
  study_cmd->add_option("--vary", study.vary,
                        "an uncertain key, in its file unit: KEY=normal:SD (mean: the case's value), KEY=uniform:LOW:HIGH, "
                        "KEY=values:A,B,... (repeatable)")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)->expected(1)->required();
  double study_alignment = 0;
  study_cmd->add_option("--alignment", study_alignment, "fix the tooth alignment psi_0 [rad] (default: uniform over one pitch)")
      ->check(finite_in(syncopt::cases::kAlignment));
  std::uint64_t study_sample = 0;
  study_cmd->add_option("--sample", study_sample, "print sample K's case (loadable as a case file) and stop")
      ->check(whole_in(0, syncopt::study::kMaxSamples - 1));
  study_cmd->add_flag("--resume", study.resume, "continue the study in --out DIR from its study.csv");
  study_cmd->add_flag("--margins", study.margins, "also each sample's cone_lock, blocking and geometry margins");

  CLI::App* calibrate_cmd =
      app.add_subcommand("calibrate", "fit case values to measured engagements: values with 95 % intervals, correlations, residuals")->fallthrough();
  syncopt::apps::CalibrateOptions calibrate;
  calibrate_cmd->add_option("--traces", calibrate.manifest, "the manifest (TOML) listing the measured traces and their operating points")
      ->required()->check(non_empty_path());
  calibrate_cmd->add_option("--fit", calibrate.fit, "a case key to fit, optionally with bounds in its file unit: KEY or KEY=LOW:HIGH (repeatable)")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)->expected(1)->required();
  calibrate_cmd->add_option("--loss", calibrate.loss, "none, or huber / cauchy: residuals beyond --loss-scale standard deviations count less")
      ->check(CLI::IsMember({"none", "huber", "cauchy"}))->capture_default_str();
  constexpr NumberRule kLossScale{0.1, 100, ""};
  calibrate_cmd->add_option("--loss-scale", calibrate.loss_scale, "where the robust loss begins, in standard deviations")
      ->check(finite_in(kLossScale))->capture_default_str();
  calibrate_cmd->add_option("--max-iterations", calibrate.max_iterations, "Levenberg-Marquardt iterations, per stage")
      ->check(CLI::Range(1, 1000))->capture_default_str();
  calibrate_cmd->add_option("--max-simulations", calibrate.max_simulations, "engagements simulated, per stage, differences included")
      ->check(CLI::Range(10, 1000000))->capture_default_str();
  CLI::App* validate_cmd =
      app.add_subcommand("validate", "compare measured engagements with the case as it is: errors per channel, phase ends, verdict")->fallthrough();
  std::string validate_manifest;
  validate_cmd->add_option("--traces", validate_manifest, "the manifest (TOML) listing the measured traces, their operating points and tolerances")
      ->required()->check(non_empty_path());

  CLI::App* duty_cmd = app.add_subcommand("duty", "a drive cycle's synchroniser engagements per gear and direction, per km (DCT preselection)")
                           ->fallthrough();
  syncopt::apps::DutyCliOptions duty;
  CLI::Option* duty_trace = duty_cmd->add_option("--cycle", duty.cycle, "the drive cycle's gear trace: CSV with time_s, gear, vehicle_speed_kmh (engine_speed_rpm, oil_temp_c where logged)")
                               ->check(non_empty_path());
  duty_cmd->add_option("--counts", duty.counts, "or a logger's counts: CSV with gear, direction (up, down, neutral), engagements_per_km, engine_speed_rpm "
                                                "(oil_temp_c, from_other_side where logged)")
      ->check(non_empty_path())
      ->excludes(duty_trace);
  duty_cmd->add_option("--accelerating", duty.accelerating_m_s2, "the intent is up above this acceleration [m/s^2]")
      ->check(finite_in(syncopt::commands::kIntentThreshold))->capture_default_str();
  duty_cmd->add_option("--decelerating", duty.decelerating_m_s2, "the intent is down below minus this acceleration [m/s^2]")
      ->check(finite_in(syncopt::commands::kIntentThreshold))->capture_default_str();

  CLI::App* life_cmd = app.add_subcommand("life", "each gear's lining over a life of a drive cycle: wear, reserve and coating used, km to wear-out")
                           ->fallthrough();
  syncopt::apps::DutyCliOptions life;
  double life_km = 0;
  CLI::Option* life_trace = life_cmd->add_option("--cycle", life.cycle, "the drive cycle's gear trace (as duty reads it)")->check(non_empty_path());
  life_cmd->add_option("--counts", life.counts, "or a logger's engagement counts (as duty reads them)")->check(non_empty_path())->excludes(life_trace);
  life_cmd->add_option("--km", life_km, "the distance to judge the life over [km]; default: the case's vehicle.life_km")
      ->check(finite_in(syncopt::commands::kLifeDistanceKm));
  life_cmd->add_option("--accelerating", life.accelerating_m_s2, "the preselection rule's up threshold [m/s^2], as for duty")
      ->check(finite_in(syncopt::commands::kIntentThreshold))->capture_default_str();
  life_cmd->add_option("--decelerating", life.decelerating_m_s2, "the preselection rule's down threshold [m/s^2], as for duty")
      ->check(finite_in(syncopt::commands::kIntentThreshold))->capture_default_str();

  // Each command's --help names the options every command takes, and what --out writes for it.
  const std::string globals =
      "Options of every command (before or after its name): --case FILE, --set KEY=VALUE (repeatable), --json (one JSON "
      "object on stdout), --out DIR (result files), --verbose (list them), --quiet (no progress), --threads N. `syncopt --help` describes them.";
  std::vector<std::string> command_names;
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    command_names.push_back(sub->get_name());
    sub->footer(globals);
  }
  check_gears_cmd->footer(globals + "\ncheck --out DIR writes the feasibility report (report.html, report.md, its figures) and check.json.");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ExtrasError& e) {
    // A misspelt command: name the likely one rather than "argument was not expected".
    const std::vector<std::string> rest = app.remaining();
    const auto word = std::find_if(rest.begin(), rest.end(), [](const std::string& w) { return !w.empty() && w[0] != '-'; });
    if (!app.get_subcommands().empty() || word == rest.end()) return cli_error(app, e);
    const std::string meant = syncopt::common::likely_meant(*word, command_names);
    std::cerr << "syncopt: error: '" << *word << "' is not a command" << (meant.empty() ? "" : "; did you mean '" + meant + "'?")
              << "\nthe commands: " << syncopt::common::quoted_list(command_names) << "\n";
    return syncopt::apps::kBadInput;
  } catch (const CLI::ParseError& e) {
    return cli_error(app, e);
  }

  try {
    // before any work; a study's directory takes its rows as they come (and resumes), so its own rules
    if (!common.out_dir.empty() && !*study_cmd && !*apply_cmd) syncopt::apps::check_output_dir(common.out_dir); // apply: --out is a file // --resume: its records are ours
    // One row per subcommand: the words it was given, into its run_ function.
    using Run = std::function<int()>;
    const std::vector<std::pair<const CLI::App*, Run>> subcommands = {
        {study_cmd, [&] {
           if (study_cmd->count("--alignment")) study.alignment_rad = study_alignment;
           if (study_cmd->count("--sample")) study.sample = study_sample;
           return syncopt::apps::run_study(common, study);
         }},
        {check_cmd, [&] {
           if (!check_file.empty()) common.case_path = check_file;
           return syncopt::apps::run_case_check(common);
         }},
        {apply_cmd, [&] { return syncopt::apps::run_case_apply(common, apply_file, apply_in_place, apply_date, apply_from, apply_pick); }},
        {simulate_cmd,
         [&] { return syncopt::apps::run_simulate(common, gear, simulate_cmd->count("--alignment") ? std::optional(alignment_rad) : std::nullopt); }},
        {check_gears_cmd, [&] {
           if (transmission) return syncopt::apps::run_check_transmission(common, transmission_cycle, strict);
           if (!compare_sets.empty())
             return syncopt::apps::run_check_compare(common, check_gear, as_list(check_temps_c_text, kOilTemps), "", "", compare_sets);
           if (compare_paths.empty())
             return syncopt::apps::run_check(common, check_gear, as_list(check_temps_c_text, kOilTemps), strict,
                                             {check_fix_margin_pct, syncopt::apps::fix_tolerances(check_tolerances), check_xlsx});
           if (!common.case_path.empty()) throw syncopt::common::InputError("", "check --compare takes the two case files itself; leave out --case");
           return syncopt::apps::run_check_compare(common, check_gear, as_list(check_temps_c_text, kOilTemps), compare_paths[0], compare_paths[1]);
         }},
        {sweep_cmd, [&] {
           if (!sweep_values_text.empty()) (void)syncopt::cases::split_list("", sweep_values_text, &sweep.values);
           if (sweep.values.empty() && sweep.steps == 0) {
             std::cerr << "syncopt: error: sweep needs --values LIST or --from A --to B --steps N\n";
             return int{syncopt::apps::kBadInput};
           }
           return syncopt::apps::run_sweep(common, sweep);
         }},
        {optimise_cmd, [&] {
           if (!optimise_transmission) return syncopt::apps::run_optimise(common, optimise);
           // The transmission's objective is the cycle's mean unless --objective says design or worst.
           if (optimise_cmd->count("--objective") == 0) optimise.objective = "mean";
           return syncopt::apps::run_optimise_transmission(common, optimise, optimise_cycle);
         }},
        {sensitivity_cmd, [&] { return syncopt::apps::run_sensitivity(common, sensitivity); }},
        {prices_cmd, [&] {
           with_temps(prices_temps_c_text);
           return syncopt::apps::run_prices(common, prices);
         }},
        {window_cmd, [&] {
           with_temps(window_temps_c_text);
           window.markers = !no_markers;
           return syncopt::apps::run_window(common, window);
         }},
        {assumptions_cmd, [&] {
           with_temps(assumptions_temps_c_text);
           return syncopt::apps::run_assumptions(common, assumptions);
         }},
        {pareto_cmd, [&] { return syncopt::apps::run_pareto(common, pareto); }},
        {whatif_cmd, [&] { return syncopt::apps::run_whatif(common, whatif_gear, as_list(whatif_temps_c_text, kOilTemps)); }},
        {calibrate_cmd, [&] { return syncopt::apps::run_calibrate(common, calibrate); }},
        {validate_cmd, [&] { return syncopt::apps::run_validate(common, validate_manifest); }},
        {maps_cmd, [&] { return syncopt::apps::run_maps(common, maps_gear); }},
        {duty_cmd, [&] { return syncopt::apps::run_duty(common, duty); }},
        {life_cmd, [&] { return syncopt::apps::run_life(common, life, life_cmd->count("--km") ? std::optional(life_km) : std::nullopt); }},
        {dragmap_cmd, [&] { return syncopt::apps::run_dragmap(common, dragmap_gear, as_list(oil_temps_c_text, kOilTemps), speed_count); }},
    };
    for (const auto& [command, run] : subcommands)
      if (*command) return run();
    // No subcommand: still validate what was given, so a bad --set is named, then ask for one.
    if (!common.sets.empty() || !common.case_path.empty()) (void)syncopt::apps::load_cases(common);
    std::cerr << app.help() << "\nsyncopt: error: a subcommand is required\n";
    return syncopt::apps::kBadInput;
  } catch (...) {
    return syncopt::apps::failure_exit(std::current_exception(), std::cerr);
  }
}
