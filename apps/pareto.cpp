// `syncopt pareto`: the front of engagement time against a second measure for one gear
// (design/pareto.hpp), with its knee; text, JSON, and with --out the CSV, one loadable case per
// front point and the figure.

#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "syncopt/apps/commands.hpp"
#include "syncopt/commands/pareto.hpp"
#include "syncopt/common/text.hpp"
#include "syncopt/apps/progress.hpp"
#include "syncopt/report/interrupt.hpp"
#include "syncopt/report/pareto_figure.hpp"
#include "syncopt/cases/case_writer.hpp"
#include "syncopt/design/pareto.hpp"

namespace syncopt::apps {

using namespace report; // figures, reports, interruption

int run_pareto(const CommonOptions& options, const ParetoOptions& o) {
  const cases::CaseSet set = load_cases(options);
  commands::ParetoOptions typed;
  if (o.gear > 0) typed.gear = o.gear;
  typed.measure = design::choice_from<design::Measure>("measure", o.versus);
  typed.points = o.points;
  typed.backends = design::options_from_words(o.solver, "", "", o.objective).backends;
  typed.objective = design::choice_from<design::Objective>("objective", o.objective);
  typed.alignments = o.alignments;
  typed.max_evaluations = o.max_evaluations;
  // Ctrl-C: the points solved so far make the front, written marked partial (exit 130).
  parallel::CancelToken token;
  const StopOnInterrupt stop(token, "the points of the front solved so far");
  std::optional<Progress> bar;
  commands::RunControl run = counted_run(options, bar, "pareto", "solves");
  run.cancel = &token;
  const auto counted = run.progress;
  run.progress = [&](std::size_t done, std::size_t total, const std::string& note) {
    const bool first = !bar;
    counted(done, total, note);
    if (first)
      bar->say("pareto: gear " + std::to_string(set.gear(typed.gear.value_or(set.default_gear)).gear.number) + ", " + std::to_string(o.points) +
               " levels of " + o.versus + " with " + o.solver);
  };
  const commands::ParetoResult r = commands::pareto(set, typed, run);
  if (bar) bar->finish();
  const model::Case& c = *r.gear;
  const design::Front& front = r.front;
  const double baseline_measure = r.baseline_measure;
  const design::Measure measure = typed.measure;

  nlohmann::json json = with_provenance(pareto_json(front, c, o.versus, o.objective, r.baseline_s, baseline_measure, r.trade_off_tolerance), set);
  json["case"] = set.source;
  if (front.interrupted) json["partial"] = true; // interrupted: the levels after the last point were not solved
  if (options.json) {
    std::cout << json.dump(2) << "\n";
  } else {
    std::cout << "pareto, case " << set.source << ", gear " << c.gear.number << ": " << o.objective << " engagement time against "
              << design::measure_key(measure) << " (" << front.solves << " solves with " << o.solver << ", " << front.dominated
              << " dominated or infeasible dropped)\n\n"
              << "point" << design_headings() << "  time [ms]  " << std::setw(28) << design::measure_key(measure) << "  solver\n";
    for (std::size_t i = 0; i < front.points.size(); ++i) {
      const auto& p = front.points[i];
      std::ostringstream m;
      m << std::setprecision(5) << p.measure;
      std::cout << std::fixed << std::setw(5) << i << design_cells(p.x) << std::setprecision(2) << std::setw(11) << p.objective_s * 1e3 << "  " << std::setw(28) << m.str() << "  " << optim::name_of(p.backend)
                << (static_cast<int>(i) == front.knee ? "  <- knee" : "") << "\n";
    }
    if (!design::has_trade_off(front, r.trade_off_tolerance))
      std::cout << "\nno trade-off: the fastest design also (nearly) minimises " << design::measure_key(measure)
                << " over the design space; the levels below it are slower without lowering it\n";
    std::cout << "\ncase design: " << std::fixed << std::setprecision(2) << r.baseline_s * 1e3 << " ms, "
              << std::setprecision(5) << baseline_measure << "\n";
    if (front.interrupted)
      std::cout << "\npartial: " << front.solves << " of " << o.points + 1 << " solves finished (interrupted)\n";
  }
  if (!options.out_dir.empty()) {
    OutputFiles files(options.out_dir);
    files.add("pareto.csv", front_csv(front));
    files.add("pareto.json", json.dump(2) + "\n");
    for (std::size_t i = 0; i < front.points.size(); ++i)
      files.add("front_" + std::to_string(i) + ".toml", "# front point " + std::to_string(i) + " of syncopt pareto --versus " + o.versus +
                                                            " from " + common::one_line(set.source) + "\n" + cases::case_to_toml(front.points[i].design));
    for (const auto& f : front_figures(front, r.baseline_s, baseline_measure)) files.add(f.name, f.content);
    say_written(files.commit(), options);
  }
  if (front.interrupted) {
    std::cerr << "syncopt: pareto interrupted: " << front.solves << " of " << o.points + 1 << " solves finished"
              << (options.out_dir.empty() ? "" : ", written to " + options.out_dir + " marked partial")
              << "; the full front needs the command run again (or fewer --points)\n";
    return stop.exit_code();
  }
  return front.points.empty() ? kResultFailed : kSuccess;
}

} // namespace syncopt::apps
