#include <iostream>

#include "syncopt/apps/commands.hpp"
#include "syncopt/report/engagement_report.hpp"
#include "syncopt/commands/simulate.hpp"

namespace syncopt::apps {

using namespace report; // figures, reports, interruption

int run_simulate(const CommonOptions& options, int gear, std::optional<double> alignment_rad) {
  const cases::CaseSet set = load_cases(options);
  commands::SimulateOptions o;
  if (gear > 0) o.gear = gear;
  o.alignment_rad = alignment_rad;
  o.record_trace = !options.out_dir.empty();
  const commands::SimulateResult simulated = commands::simulate(set, o);
  const model::Case& c = *simulated.gear;
  const model::EngagementResult& r = simulated.result;

  nlohmann::json json = engagement_to_json(r);
  json["case"] = set.source;
  json["gear"] = c.gear.number;
  json = with_provenance(std::move(json), set);
  if (options.json) std::cout << json.dump(2) << "\n";
  else std::cout << "gear " << c.gear.number << " (" << c.operating.previous_gear << "-" << c.gear.number << " shift), case "
                 << set.source << "\n" << engagement_to_text(r);

  if (!options.out_dir.empty()) {
    OutputFiles files(options.out_dir);
    const std::string csv = trace_to_csv(r);
    files.add("trace.csv", csv);
    files.add("summary.json", json.dump(2) + "\n");
    if (!options.quiet) std::cerr << "plotting with gnuplot...\n";
    const auto figures = engagement_figures(c, r, csv);
    for (const auto& f : figures) files.add(f.name, f.content);
    say_written(files.commit(), options);
  }
  return r.outcome == model::Outcome::Engaged ? kSuccess : kResultFailed;
}

} // namespace syncopt::apps
