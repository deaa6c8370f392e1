// `syncopt optimise`: per gear, the cone and chamfer geometry that engages fastest with every
// constraint satisfied, by NLopt and/or Ipopt; gears in parallel.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "apps/commands.hpp"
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

// Every selected gear with every solver, on `threads` workers, telling on stderr how far it is.
std::vector<GearOptimum> optimise_study(const cases::CaseSet& set, const OptimiseCliOptions& cli, const design::OptimiseOptions& o,
                                        int threads) {
  design::OptimiseProgress progress;
  progress.started = [](int gear, optim::Backend b) { std::cerr << "optimise: gear " << gear << " with " << optim::name_of(b) << "...\n"; };
  if (cli.progress)
    progress.working = [](int gear, optim::Backend b, int evaluations, double best_s) {
      std::cerr << "optimise: gear " << gear << " " << optim::name_of(b) << ": " << evaluations << " evaluations, best feasible "
                << (std::isnan(best_s) ? std::string("none yet") : std::to_string(best_s * 1e3) + " ms") << "\n";
    };
  // The objective is an engagement time (design, mean or worst): said in ms, as the progress lines say it.
  progress.done = [objective = cli.objective](const GearOptimum& g) {
    const optim::SolveResult& r = g.result;
    std::ostringstream line;
    line << "optimise: gear " << g.gear << " " << optim::name_of(g.backend) << ": " << optim::name_of(r.status)
         << (r.feasible ? ", feasible" : ", infeasible") << ", " << objective << " engagement time " << std::fixed << std::setprecision(2)
         << r.values.objective * 1e3 << " ms, " << r.evaluations << " evaluations, " << std::setprecision(1) << r.wall_s << " s";
    std::cerr << line.str() << "\n";
  };
  return design::optimise_gears(selected_gears(set, cli.gear), o, threads, progress);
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
  const design::OptimiseOptions typed = typed_options(o);
  const design::Objective objective = typed.objective;
  const std::vector<GearOptimum> results = optimise_study(set, o, typed, options.threads);
  const nlohmann::json json = optimise_json(set, typed, results);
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
    std::cout << "\nactive constraints:\n";
    for (const auto& g : results) {
      std::cout << "  gear " << g.gear << " " << optim::name_of(g.backend) << ":";
      for (const auto& a : g.active_constraints()) std::cout << " " << a << ";";
      std::cout << "\n";
    }
  }
  if (!options.out_dir.empty()) {
    OutputFiles files(options.out_dir);
    for (const auto& g : results) {
      const std::string stem = "gear" + std::to_string(g.gear) + "_" + std::string(optim::name_of(g.backend));
      // The design as a drawing states it: on the manufacturing grid where a grid point around the
      // optimum passes the re-check, else the exact optimum (and the file says so).
      std::ostringstream header;
      header << "# optimised by syncopt optimise (" << optim::name_of(g.backend) << ", seed " << o.seed << ") from " << set.source << "\n";
      if (g.rounded.feasible)
        header << "# rounded to 0.01 deg and 0.1 mm and re-checked: objective " << std::setprecision(6)
               << g.rounded.evaluation.objective_s * 1e3 << " ms (unrounded " << g.evaluation.objective_s * 1e3 << " ms)\n";
      else
        header << "# exact optimum: no design on the 0.01 deg / 0.1 mm grid around it passes the re-check\n";
      files.add("optimised_" + stem + ".toml", header.str() + cases::case_to_toml(g.rounded.feasible ? g.rounded_design : g.design));
      files.add("evaluations_" + stem + ".csv", evaluations_csv(g));
    }
    files.add("optimise.json", json.dump(2) + "\n");
    for (const auto& f : convergence_figures(results)) files.add(f.name, f.content);
    say_written(files.commit(), options);
  }
  return all_feasible ? kSuccess : kResultFailed;
}

} // namespace syncopt::apps
