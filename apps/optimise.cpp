// `syncopt optimise`: per gear, the cone and chamfer geometry that engages fastest with every
// constraint satisfied, by NLopt and/or Ipopt; gears in parallel.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "syncopt/apps/commands.hpp"
#include "syncopt/common/text.hpp"
#include "syncopt/apps/progress.hpp"
#include "syncopt/apps/solve_records.hpp"
#include "syncopt/optim/evaluation_log.hpp"
#include "syncopt/report/interrupt.hpp"
#include "syncopt/report/provenance.hpp"
#include "syncopt/report/engagement_report.hpp"
#include "syncopt/report/fixes.hpp"
#include "syncopt/parallel/work_pool.hpp"
#include "syncopt/design/gear_optimum.hpp"
#include "syncopt/model/oil.hpp"
#include "syncopt/report/colours.hpp"
#include "syncopt/report/optimise_files.hpp"
#include "syncopt/report/results_json.hpp"
#include "syncopt/optim/backend.hpp"
#include "syncopt/optim/solve.hpp"

namespace syncopt::apps {

using namespace report; // figures, reports, interruption
using design::GearOptimum;

namespace {

// Every selected gear with every solver, on `threads` workers, telling on stderr how far it is:
// solves done, and the running one's gear, solver, evaluations and best feasible time.
std::vector<GearOptimum> optimise_study(const CommonOptions& options, const cases::CaseSet& set, const OptimiseCliOptions& cli,
                                        const design::OptimiseOptions& o) {
  const std::vector<const model::Case*> gears = selected_gears(set, cli.gear);
  const std::size_t solvers = o.backends.empty() ? optim::backends().size() : o.backends.size();
  Progress bar(options, "optimise", gears.size() * solvers, "solves");
  design::OptimiseProgress progress;
  if (cli.progress)
    progress.working = [&bar, objective = cli.objective](int gear, optim::Backend b, int evaluations, double best_s) {
      std::ostringstream note;
      note << "gear " << gear << " " << optim::name_of(b) << ": " << evaluations << " evaluations, best feasible " << objective
           << " time ";
      if (std::isnan(best_s)) note << "none yet";
      else note << std::fixed << std::setprecision(2) << best_s * 1e3 << " ms";
      bar.advance(0, note.str());
    };
  // After the solves, the re-check and the rounding's grid points: each a whole scope, seconds on a large envelope.
  progress.finishing = [&bar](int gear, optim::Backend b, const std::string& what) {
    bar.advance(0, "gear " + std::to_string(gear) + " " + std::string(optim::name_of(b)) + ": " + what);
  };
  // The objective is an engagement time (design, mean or worst): said in ms, as the progress lines say it.
  progress.done = [&bar, objective = cli.objective](const GearOptimum& g) {
    const optim::SolveResult& r = g.result;
    std::ostringstream line;
    line << "optimise: gear " << g.gear << " " << optim::name_of(g.backend) << ": " << optim::name_of(r.status)
         << (r.feasible ? ", feasible" : ", infeasible") << ", " << objective << " engagement time " << std::fixed << std::setprecision(2)
         << r.values.objective * 1e3 << " ms, " << r.evaluations << " evaluations, " << std::setprecision(1) << r.wall_s << " s";
    bar.say(line.str());
    bar.advance();
  };
  return design::optimise_gears(gears, o, options.threads, progress);
}

} // namespace

design::OptimiseOptions typed_options(const OptimiseCliOptions& cli) {
  design::OptimiseOptions o = design::options_from_words(cli.solver, cli.algorithm, cli.cones, cli.objective);
  o.starts = cli.starts;
  o.seed = cli.seed;
  o.alignments = cli.alignments;
  o.max_evaluations = cli.max_evaluations;
  o.cancel = cli.cancel;
  return o;
}

int run_optimise(const CommonOptions& options, const OptimiseCliOptions& o) {
  const cases::CaseSet set = load_cases(options);
  design::OptimiseOptions typed = typed_options(o);
  const design::Objective objective = typed.objective;
  const std::string fingerprint = resume_fingerprint(set, o.gear, typed);
  SolveRecords records;
  if (o.resume) {
    records.resume_from(options, fingerprint, "optimise");
    typed.replay = records.replay();
  }
  // Ctrl-C: the finished solves are kept, and every solve's evaluations, to go on with --resume.
  typed.recorded = records.recorder();
  parallel::CancelToken token;
  typed.cancel = &token;
  typed.keep_finished = true;
  const StopOnInterrupt stop(token, "the finished solves and the evaluations of the others");
  const std::vector<GearOptimum> all = optimise_study(options, set, o, typed);
  std::vector<GearOptimum> results;
  nlohmann::json unfinished = nlohmann::json::array();
  for (const auto& g : all) {
    if (g.finished) results.push_back(g);
    else unfinished.push_back({{"gear", g.gear}, {"solver", optim::name_of(g.backend)}});
  }
  nlohmann::json json = optimise_json(set, typed, results);
  if (stop.interrupted()) {
    json["partial"] = true; // interrupted: the solves in "unfinished" did not end
    json["unfinished"] = unfinished;
  }
  bool all_feasible = true; // the headline follows the re-check
  for (const auto& g : results) all_feasible = all_feasible && g.recheck_feasible;
  if (options.json) {
    std::cout << json.dump(2) << "\n";
  } else {
    std::cout << "optimise, case " << set.source << " (" << optim::backend_versions() << ", seed " << o.seed << ", objective "
              << o.objective << ", "
              << (objective == design::Objective::Design ? std::to_string(o.alignments) + " alignments" : "the case's envelope")
              << ")\n\n"
              << "gear  solver  cones" << design_headings() << "  optimum [ms]  baseline [ms]  change   evals  wall [s]  verdict\n";
    for (const auto& g : results) {
      const auto& x = g.result.x;
      std::cout << std::fixed << std::setw(4) << g.gear << "  " << std::left << std::setw(6) << optim::name_of(g.backend) << std::right
                << std::setw(7) << g.cone_count << design_cells(x) << std::setprecision(2) << std::setw(14) << g.evaluation.objective_s * 1e3 << std::setw(15) << g.baseline_objective_s * 1e3
                << std::setprecision(1) << std::setw(7) << (g.evaluation.objective_s / g.baseline_objective_s - 1) * 100 << " %"
                << std::setw(7) << g.evaluations << std::setprecision(2) << std::setw(10) << g.wall_s << "  "
                << (g.recheck_feasible ? "feasible" : "INFEASIBLE") << " (re-check; solver: " << optim::name_of(g.result.status) << ")\n";
    }
    if (objective != design::Objective::Design) {
      std::cout << "\nworst operating point of each optimum:\n";
      for (const auto& g : results) {
        const design::PointResult& w = g.evaluation.worst();
        std::cout << "  gear " << g.gear << " " << optim::name_of(g.backend) << ": " << w.point.label() << ", " << std::setprecision(2)
                  << w.time_s * 1e3 << " ms (" << g.evaluation.points.size() << " points, " << model::name_of(w.outcome) << ")\n";
      }
    }
    // The baseline's verdict over the optimiser's scope: where it fails there, the condition and
    // its margin; check's scope (the design shift and the drag map) is narrower, so the two can
    // disagree on one design (issue 36 item 2).
    std::cout << "\nbaseline (the case's design) over the same scope ("
              << (objective == design::Objective::Design ? "the design shift at " + std::to_string(o.alignments) + " alignments"
                                                          : "the case's envelope, " + std::to_string(results.empty() ? 0 : results.front().evaluation.points.size()) + " points")
              << ", the drag map):\n";
    for (const auto& g : results) {
      std::cout << "  gear " << g.gear << " " << optim::name_of(g.backend) << ": " << (g.baseline_feasible ? "feasible" : "INFEASIBLE");
      for (std::size_t i = 0; i < g.baseline_failing.size(); ++i) std::cout << (i ? "; " : ": ") << g.baseline_failing[i];
      std::cout << "\n";
    }
    if (objective != design::Objective::Design)
      std::cout << "  (check judges the design shift and the case's severe shift only: a design can pass check and fail here)\n";
    std::cout << "\nactive constraints:\n";
    for (const auto& g : results) {
      std::cout << "  gear " << g.gear << " " << optim::name_of(g.backend) << ":";
      for (const auto& a : g.active_constraints()) std::cout << " " << a << ";";
      std::cout << "\n";
    }
    if (stop.interrupted())
      std::cout << "\npartial: " << results.size() << " of " << all.size() << " solves finished (interrupted)\n";
    // Each gear's best re-checked optimum, as its optimised_*.toml holds it (rounded where that passes).
    std::map<int, const GearOptimum*> best;
    for (const auto& g : results)
      if (g.recheck_feasible && (!best.count(g.gear) || g.evaluation.objective_s < best[g.gear]->evaluation.objective_s)) best[g.gear] = &g;
    for (const auto& [gear, g] : best) {
      const model::Case& design = g->rounded.feasible ? g->rounded_design : g->design;
      const std::string words = report::design_set_words(set.gear(gear), design, set.address_of(gear));
      if (words.empty()) continue;
      std::cout << "\nto write gear " << gear << "'s optimum into the case (" << optim::name_of(g->backend) << ", "
                << (g->rounded.feasible ? "rounded" : "exact") << ", as optimised_gear" << gear << "_" << optim::name_of(g->backend) << ".toml holds it):\n  "
                << report::case_apply_line(set.source, words) << "\n";
    }
  }
  if (!options.out_dir.empty()) {
    OutputFiles files(options.out_dir);
    for (const auto& g : results) {
      const std::string stem = "gear" + std::to_string(g.gear) + "_" + std::string(optim::name_of(g.backend));
      files.add("optimised_" + stem + ".toml", optimised_case_file(g, o.seed, set.source));
      files.add("evaluations_" + stem + ".csv", evaluations_csv(g));
    }
    files.add("optimise.json", json.dump(2) + "\n");
    if (!results.empty())
      for (const auto& f : convergence_figures(results)) files.add(f.name, f.content);
    if (stop.interrupted()) records.add_to(files, fingerprint);
    say_written(files.commit(), options);
  }
  if (stop.interrupted()) {
    const std::size_t recorded = records.recorded();
    std::cerr << "syncopt: optimise interrupted: " << results.size() << " of " << all.size() << " solves finished"
              << (options.out_dir.empty()
                      ? "; nothing was written (with --out DIR the finished solves and the evaluations are kept, and --resume goes on)"
                      : ", written to " + options.out_dir + " marked partial with " + std::to_string(recorded) +
                            " evaluations; the same command with --resume goes on from them")
              << "\n";
    return stop.exit_code();
  }
  return all_feasible ? kSuccess : kResultFailed;
}

} // namespace syncopt::apps
