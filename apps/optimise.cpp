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

#include "apps/commands.hpp"
#include "common/text.hpp"
#include "apps/progress.hpp"
#include "optim/evaluation_log.hpp"
#include "report/interrupt.hpp"
#include "report/provenance.hpp"
#include "report/engagement_report.hpp"
#include "parallel/work_pool.hpp"
#include "cases/case_writer.hpp"
#include "design/gear_optimum.hpp"
#include "model/oil.hpp"
#include "report/colours.hpp"
#include "report/results_json.hpp"
#include "optim/backend.hpp"
#include "optim/solve.hpp"

namespace syncopt::apps {

using namespace report; // figures, reports, interruption
using design::GearOptimum;

namespace {

// Each back end its own dash (the first solid), in the back-end table's order.
std::string dash_of(optim::Backend b) {
  const auto& table = optim::backends();
  for (std::size_t i = 1; i < table.size(); ++i)
    if (table[i].id == b) return " dt " + std::to_string(i + 1);
  return "";
}


std::string evaluations_csv(const GearOptimum& g) {
  std::ostringstream os;
  os << std::setprecision(10) << "index,start";
  for (const auto& v : g.variables) os << "," << v.name;
  os << ",objective_s";
  for (const auto& n : g.names) os << "," << n << "_margin"; // (limit - value) / limit, >= 0 satisfied
  os << ",ok,feasible\n";
  int i = 0;
  for (const auto& e : g.result.record) {
    os << i++ << "," << e.start;
    for (double x : e.x) os << "," << x;
    os << "," << e.values.objective;
    for (size_t k = 0; k < g.names.size(); ++k) os << "," << (k < e.values.constraints.size() ? e.values.constraints[k] : NAN);
    os << "," << e.values.ok << "," << e.feasible << "\n";
  }
  return os.str();
}

std::vector<Figure> convergence_figures(const std::vector<GearOptimum>& all) {
  std::ostringstream data, plot;
  int block = 0;
  plot << "plot ";
  for (const auto& g : all) {
    double best = INFINITY;
    int i = 0;
    for (const auto& e : g.result.record) {
      if (e.feasible) best = std::min(best, e.values.objective);
      if (std::isfinite(best)) data << i << " " << best * 1e3 << "\n";
      ++i;
    }
    data << "\n\n";
    plot << (block ? ", " : "") << "'convergence.dat' index " << block << " with lines lw 2 " << gear_colour(g.gear)
         << dash_of(g.backend) << " title 'gear " << g.gear << " " << optim::name_of(g.backend) << "'";
    ++block;
  }
  std::string script;
  const Canvas canvas{800, 520};
  for (const std::string ext : {"svg", "png"})
    script += begin_figure("convergence", ext, canvas) + "set grid\n" + std::string(kKeyBelow) +
              title_command("Best feasible objective against evaluations, each gear and solver", canvas) +
              "set xlabel 'evaluation'\nset ylabel 'mean engagement time [ms]'\n" + plot.str() + "\n";
  return run_gnuplot(script, "convergence.dat", data.str(), {"convergence.svg", "convergence.png"});
}

} // namespace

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

// What a resumed run must share with the interrupted one for its records to answer the same
// points: the resolved case and every option that changes a solve's path, as the typed options
// have it (a default spelt out, `--algorithm cobyla`, is the same run as the default left out).
std::string resume_fingerprint(const cases::CaseSet& set, const std::string& gear, const design::OptimiseOptions& o) {
  std::ostringstream os;
  os << "syncopt optimise resume 2\ncase_sha256 " << report::provenance_of(set).case_sha256 << "\ngear " << gear << "\nsolver";
  for (optim::Backend b : o.backends) os << " " << optim::name_of(b);
  os << "\nalgorithm " << common::name_of(o.algorithm) << "\ncones";
  for (int n : o.cone_counts) os << " " << n;
  os << "\nstarts " << o.starts << "\nseed " << o.seed << "\nobjective " << common::name_of(o.objective) << "\nalignments "
     << o.alignments << "\nmax_evaluations " << o.max_evaluations << "\n";
  return os.str();
}

constexpr const char* kFingerprintFile = "resume.fingerprint";
constexpr const char* kLogPrefix = "resume_";
constexpr const char* kLogSuffix = ".evaluations";
constexpr std::uintmax_t kMaxRecordBytes = std::uintmax_t{256} << 20; // a record line per evaluation: far more than any run writes

// The records of the interrupted run in DIR, by solve key; OutputError when DIR holds none or
// they were made by another case or other options.
std::map<std::string, optim::EvaluationReplay> read_resume(const std::string& dir, const std::string& fingerprint) {
  namespace fs = std::filesystem;
  const fs::path file = fs::path(dir) / kFingerprintFile;
  if (!fs::is_regular_file(file))
    throw OutputError("--resume: " + file.string() + " does not exist: --out " + dir +
                      " holds no interrupted optimise (an interrupted run writes it); run without --resume");
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (text.str() != fingerprint) {
    std::istringstream was(text.str()), now(fingerprint);
    std::string a, b;
    while (std::getline(was, a) && std::getline(now, b) && a == b) {
    }
    throw OutputError("--resume: " + dir + " was interrupted with another case or options (" + a + " there, " + b +
                      " now); give the same --case, --set and optimise options, or run without --resume");
  }
  std::map<std::string, optim::EvaluationReplay> replay;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(kLogPrefix, 0) != 0 || name.size() <= std::strlen(kLogPrefix) + std::strlen(kLogSuffix) ||
        name.compare(name.size() - std::strlen(kLogSuffix), std::string::npos, kLogSuffix) != 0)
      continue;
    // A FIFO or device in a record's place would block the read for ever (issue 36 item 14).
    if (!e.is_regular_file() || e.file_size() > kMaxRecordBytes)
      throw OutputError("--resume: " + e.path().string() + (e.is_regular_file() ? " is larger than a record can be" : " is not a regular file") +
                        "; an interrupted run writes its records as files: remove it, or run without --resume");
    std::ifstream log(e.path(), std::ios::binary);
    std::ostringstream content;
    content << log.rdbuf();
    const std::string key = name.substr(std::strlen(kLogPrefix), name.size() - std::strlen(kLogPrefix) - std::strlen(kLogSuffix));
    try {
      replay.emplace(key, optim::EvaluationReplay(optim::evaluations_from_text(content.str(), e.path().string())));
    } catch (const std::invalid_argument& error) {
      throw OutputError(std::string("--resume: ") + error.what());
    }
  }
  return replay;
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
  std::map<std::string, optim::EvaluationReplay> replay;
  if (o.resume) {
    if (options.out_dir.empty()) throw OutputError("--resume continues the interrupted run in --out DIR; give --out DIR");
    replay = read_resume(options.out_dir, fingerprint);
    typed.replay = &replay;
    if (!options.quiet) {
      std::size_t recorded = 0;
      for (const auto& [key, r] : replay) recorded += r.size();
      std::cerr << "optimise: resuming from " << recorded << " recorded evaluations of " << replay.size() << " solves in "
                << options.out_dir << "\n";
    }
  }
  // Ctrl-C: the finished solves are kept, and every solve's evaluations, to go on with --resume.
  std::map<std::string, std::vector<optim::Evaluation>> logs;
  std::mutex logs_lock;
  typed.recorded = [&](const std::string& key, const optim::Evaluation& e) {
    std::lock_guard hold(logs_lock);
    logs[key].push_back(e);
  };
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
                  << w.time_s * 1e3 << " ms (" << g.evaluation.points.size() << " points, " << w.outcome << ")\n";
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
  }
  if (!options.out_dir.empty()) {
    OutputFiles files(options.out_dir);
    for (const auto& g : results) {
      const std::string stem = "gear" + std::to_string(g.gear) + "_" + std::string(optim::name_of(g.backend));
      // The design as a drawing states it: on the manufacturing grid where a grid point around the
      // optimum passes the re-check, else the exact optimum (and the file says so).
      std::ostringstream header;
      header << "# optimised by syncopt optimise (" << optim::name_of(g.backend) << ", seed " << o.seed << ") from " << common::one_line(set.source) << "\n";
      if (g.rounded.feasible)
        header << "# rounded to 0.01 deg and 0.1 mm and re-checked: objective " << std::setprecision(6)
               << g.rounded.evaluation.objective_s * 1e3 << " ms (unrounded " << g.evaluation.objective_s * 1e3 << " ms)\n";
      else
        header << "# exact optimum: no design on the 0.01 deg / 0.1 mm grid around it passes the re-check\n";
      files.add("optimised_" + stem + ".toml", header.str() + cases::case_to_toml(g.rounded.feasible ? g.rounded_design : g.design));
      files.add("evaluations_" + stem + ".csv", evaluations_csv(g));
    }
    files.add("optimise.json", json.dump(2) + "\n");
    if (!results.empty())
      for (const auto& f : convergence_figures(results)) files.add(f.name, f.content);
    if (stop.interrupted()) {
      files.add(kFingerprintFile, fingerprint);
      for (const auto& [key, evaluations] : logs) files.add(kLogPrefix + key + kLogSuffix, optim::evaluations_text(evaluations));
    }
    say_written(files.commit(), options);
  }
  if (stop.interrupted()) {
    std::size_t recorded = 0;
    for (const auto& [key, evaluations] : logs) recorded += evaluations.size();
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
