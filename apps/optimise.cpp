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
#include "apps/work_pool.hpp"
#include "cases/case_writer.hpp"
#include "design/rounding.hpp"
#include "design/synchroniser_problem.hpp"
#include "model/oil.hpp"
#include "report/colours.hpp"
#include "optim/backend.hpp"
#include "optim/solve.hpp"

namespace syncopt::apps {

using namespace report; // figures, reports, interruption

namespace {

// Each back end its own dash (the first solid), in the back-end table's order.
std::string dash_of(optim::Backend b) {
  const auto& table = optim::backends();
  for (std::size_t i = 1; i < table.size(); ++i)
    if (table[i].id == b) return " dt " + std::to_string(i + 1);
  return "";
}


struct GearOptimum {
  int gear = 0;
  optim::Backend backend = optim::Backend::NLopt;
  int cone_count = 1;
  optim::SolveResult result;
  std::vector<std::string> names;
  std::vector<optim::Variable> variables;
  model::Case design;
  double baseline_objective_s = 0;
  int evaluations = 0;
  double wall_s = 0;
  bool recheck_feasible = false;
  design::Objective objective = design::Objective::Design;
  design::DesignEvaluation evaluation; ///< of the optimum, as the re-check saw it
  design::RoundedDesign rounded;       ///< on the manufacturing grid, re-checked
  model::Case rounded_design;
  int failed_alignments() const {
    int n = 0;
    for (const auto& p : evaluation.points) n += p.failed_alignments;
    return n;
  }
};

std::vector<std::string> active_constraints(const GearOptimum& g) {
  std::vector<std::string> active;
  for (size_t i = 0; i < g.names.size(); ++i) {
    // Active: the margin is (nearly) used up. Ipopt's multipliers are reported beside it in the
    // JSON; an interior-point method leaves small positive ones on inactive constraints too.
    if (std::abs(g.result.values.constraints[i]) < 2e-3) active.push_back(g.names[i]);
  }
  for (size_t i = 0; i < g.variables.size(); ++i) {
    const optim::Variable& v = g.variables[i];
    const double span = v.upper - v.lower;
    if (g.result.x[i] - v.lower < 1e-3 * span) active.push_back(v.name + " at its lower bound");
    if (v.upper - g.result.x[i] < 1e-3 * span) active.push_back(v.name + " at its upper bound");
  }
  return active;
}

GearOptimum optimise_gear(const model::Case& c, optim::Backend backend, const optim::SolverOptions& base_options,
                          const std::vector<int>& cone_counts, design::Objective objective, int alignments) {
  GearOptimum best;
  best.gear = c.gear.number;
  best.backend = backend;
  best.objective = objective;
  bool have = false, have_baseline = false;
  std::unique_ptr<design::SynchroniserProblem> kept;
  for (int n : cone_counts) {
    auto problem = std::make_unique<design::SynchroniserProblem>(c, n, objective, alignments);
    if (n == c.cone.count) best.baseline_objective_s = problem->start_evaluation().objective_s, have_baseline = true;
    optim::SolverOptions options = base_options;
    options.backend = backend;
    optim::SolveResult r = optim::solve(*problem, options);
    best.evaluations += r.evaluations;
    best.wall_s += r.wall_s;
    const bool better = !have || (r.feasible && !best.result.feasible) ||
                        (r.feasible == best.result.feasible && r.values.objective < best.result.values.objective);
    if (better) {
      best.cone_count = n;
      best.result = r;
      best.names = problem->constraint_names();
      best.variables = problem->variables();
      best.design = problem->design(r.x);
      kept = std::move(problem);
      have = true;
    }
  }
  if (!have_baseline) // the case's own cone count was not among those solved
    best.baseline_objective_s = design::DesignEvaluator(c, objective, alignments).evaluate(c).objective_s;
  // Re-check the optimum (never trust a solver's own report): every constraint as reported, over the full drag
  // map, with the same engagements the optimiser evaluated.
  best.evaluation = kept->evaluator().evaluate(best.design);
  best.recheck_feasible = kept->evaluator().recheck(best.evaluation).feasible;
  best.rounded = design::round_to_manufacturable(*kept, best.result.x);
  best.rounded_design = kept->design(best.rounded.x);
  return best;
}

nlohmann::json envelope_json(const design::DesignEvaluation& e) {
  nlohmann::json list = nlohmann::json::array();
  const double rpm = model::kRpmPerRadS;
  for (const design::PointResult& p : e.points)
    list.push_back(nlohmann::json{{"shift", std::to_string(p.point.previous_gear) + "-" + std::to_string(e.design.gear.number) +
                                  (p.point.upshift ? " upshift" : " downshift")},
                    {"engine_speed_rpm", p.point.engine_speed_rad_s * rpm},
                    {"oil_temp_c", p.point.oil_temperature_k - model::kCelsiusToKelvin},
                    {"friction", design::to_string(p.point.friction)},
                    {"weight", p.point.weight},
                    {"total_time_s", p.time_s},
                    {"slowest_alignment_s", p.slowest_s},
                    {"time_limit_s", p.point.time_limit_s},
                    {"failed_alignments", p.failed_alignments},
                    {"outcome", p.outcome}});
  return list;
}

nlohmann::json optimum_json(const GearOptimum& g) {
  nlohmann::json margins = nlohmann::json::object();
  for (size_t i = 0; i < g.names.size(); ++i) margins[g.names[i]] = g.result.values.constraints[i];
  nlohmann::json multipliers = nlohmann::json::object();
  for (size_t i = 0; i < g.result.multipliers.size() && i < g.names.size(); ++i) multipliers[g.names[i]] = g.result.multipliers[i];
  const auto& x = g.result.x;
  return {{"gear", g.gear},
          {"solver", optim::name_of(g.backend)},
          {"status", optim::name_of(g.result.status)},
          {"message", g.result.message},
          {"design", design_json(x, g.cone_count)},
          {"objective_s", g.evaluation.objective_s}, // worst: the largest point time itself, not the epigraph variable
          {"baseline_objective_s", g.baseline_objective_s},
          // One verdict, the re-check's; what each stage said is named apart: the solver's status,
          // the solver's own feasibility of its returned point, the re-check, the rounded design.
          {"feasible", g.recheck_feasible},
          {"solver_feasible", g.result.feasible},
          {"recheck_feasible", g.recheck_feasible},
          {"failed_alignments", g.failed_alignments()},
          {"objective", design::to_string(g.objective)},
          {"manufacturable", {{"design", design_json(g.rounded.x, g.cone_count)},
                              {"objective_s", g.rounded.evaluation.objective_s},
                              {"feasible", g.rounded.feasible}}},
          {"envelope", envelope_json(g.evaluation)},
          {"active_constraints", active_constraints(g)},
          {"margins", margins},
          {"multipliers", multipliers},
          {"evaluations", g.evaluations},
          {"wall_s", g.wall_s}};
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
  for (const std::string term : {"svg size 800,450 dynamic", "pngcairo size 800,450"}) {
    const std::string ext = term.rfind("svg", 0) == 0 ? "svg" : "png";
    script += "set terminal " + term + " noenhanced\nset output 'convergence." + ext +
              "'\nset grid\nset key outside right\nset title 'Best feasible objective against evaluations'\n"
              "set xlabel 'evaluation'\nset ylabel 'mean engagement time [ms]'\n" + plot.str() + "\n";
  }
  return run_gnuplot(script, "convergence.dat", data.str(), {"convergence.svg", "convergence.png"});
}

} // namespace

namespace {

struct OptimiseRun {
  std::vector<GearOptimum> results;
  nlohmann::json json;
  bool all_feasible = true;
};

// Every selected gear with every solver, on `threads` workers: the optima and the JSON object.
OptimiseRun optimise_study(const cases::CaseSet& set, const OptimiseOptions& o, int threads) {
  const auto gears = selected_gears(set, o.gear);
  const design::Objective objective = design::objective_from(o.objective);
  if (objective != design::Objective::Design)
    for (const model::Case* c : gears)
      if (design::envelope_points(*c).empty())
        throw std::invalid_argument("--objective " + o.objective + ": gear " + std::to_string(c->gear.number) +
                                    " has no operating envelope; give the case an [envelope] (envelope.engine_speeds_rpm, "
                                    "envelope.oil_temps_c) or use --objective design");
  const std::vector<optim::Backend> backends = backends_of(o.solver);
  optim::SolverOptions base;
  base.algorithm = optim::parse_nlopt_algorithm(o.algorithm).value(); // checked by check_optimise_options
  base.starts = o.starts;
  base.seed = o.seed;
  base.max_evaluations = o.max_evaluations;
  base.threads = threads; // a finite difference's points, inside each job
  base.cancel = o.cancel;
  struct Job {
    const model::Case* c;
    optim::Backend backend;
  };
  std::vector<Job> jobs;
  for (const model::Case* c : gears)
    for (const optim::Backend b : backends) jobs.push_back({c, b});
  std::vector<GearOptimum> results(jobs.size());
  std::mutex progress;
  run_parallel(jobs.size(), threads, [&](std::size_t i) {
    {
      std::lock_guard<std::mutex> lock(progress);
      std::cerr << "optimise: gear " << jobs[i].c->gear.number << " with " << optim::name_of(jobs[i].backend) << "...\n";
    }
    std::vector<int> counts;
    if (o.cones == "auto") counts = {1, 2, 3};
    else if (o.cones.empty()) counts = {jobs[i].c->cone.count};
    else counts = {std::stoi(o.cones)};
    optim::SolverOptions job_options = base;
    if (o.progress) {
      auto last = std::chrono::steady_clock::now();
      job_options.progress = [&, i, last](int evaluations, double best_s) mutable {
        const auto now = std::chrono::steady_clock::now();
        if (now - last < std::chrono::seconds(2)) return;
        last = now;
        std::lock_guard<std::mutex> lock(progress);
        std::cerr << "optimise: gear " << jobs[i].c->gear.number << " " << optim::name_of(jobs[i].backend) << ": " << evaluations
                  << " evaluations, best feasible " << (std::isnan(best_s) ? std::string("none yet") : std::to_string(best_s * 1e3) + " ms")
                  << "\n";
      };
    }
    results[i] = optimise_gear(*jobs[i].c, jobs[i].backend, job_options, counts, objective, o.alignments);
    std::lock_guard<std::mutex> lock(progress);
    std::cerr << "optimise: gear " << results[i].gear << " " << optim::name_of(results[i].backend) << ": " << results[i].result.brief() << "\n";
  });

  nlohmann::json list = nlohmann::json::array();
  bool all_feasible = true;
  for (const auto& g : results) {
    list.push_back(optimum_json(g));
    all_feasible = all_feasible && g.recheck_feasible; // the headline follows the re-check
  }
  nlohmann::json json = with_provenance({{"case", set.source}, {"seed", o.seed}, {"objective", o.objective}, {"versions", optim::backend_versions()}, {"gears", list}}, set);
  return {std::move(results), std::move(json), all_feasible};
}

} // namespace

void check_optimise_options(const OptimiseOptions& o) {
  auto one_of = [](const std::string& name, const std::string& value, const std::vector<std::string>& accepted) {
    if (std::find(accepted.begin(), accepted.end(), value) == accepted.end())
      throw std::invalid_argument(name + " '" + value + "' is not one of " + quoted_list(accepted));
  };
  auto within = [](const std::string& name, int value, int low, int high) {
    if (value < low || value > high)
      throw std::invalid_argument(name + " " + std::to_string(value) + " is outside [" + std::to_string(low) + ", " + std::to_string(high) + "]");
  };
  one_of("solver", o.solver, solver_choices());
  std::vector<std::string> algorithms = algorithm_choices();
  algorithms.insert(algorithms.begin(), ""); // the default
  one_of("algorithm", o.algorithm, algorithms);
  one_of("cones", o.cones, {"", "1", "2", "3", "auto"});
  one_of("objective", o.objective, {"design", "mean", "worst"});
  within("starts", o.starts, 1, kMaxStarts);
  within("alignments", o.alignments, 1, kMaxAlignments);
  within("max_evaluations", o.max_evaluations, kMinEvaluations, kMaxEvaluations);
}

nlohmann::json optimise_to_json(const cases::CaseSet& set, const OptimiseOptions& o, int threads) {
  check_optimise_options(o);
  return optimise_study(set, o, threads > 0 ? threads : default_threads()).json;
}

int run_optimise(const CommonOptions& options, const OptimiseOptions& o) {
  const cases::CaseSet set = load_cases(options);
  const design::Objective objective = design::objective_from(o.objective);
  OptimiseRun run = optimise_study(set, o, options.threads);
  const std::vector<GearOptimum>& results = run.results;
  const nlohmann::json& json = run.json;
  const bool all_feasible = run.all_feasible;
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
      for (const auto& a : active_constraints(g)) std::cout << " " << a << ";";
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
    for (const auto& path : files.commit()) std::cerr << "wrote " << path.string() << "\n";
  }
  return all_feasible ? kSuccess : kResultFailed;
}

} // namespace syncopt::apps
