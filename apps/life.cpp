// `syncopt life`: commands::life in the command line's words: each gear's lining over a life as
// text or JSON, and with --out the JSON, the cycle's engagements, the burst and the figures.

#include <iostream>

#include "syncopt/apps/commands.hpp"
#include "syncopt/commands/life.hpp"
#include "syncopt/report/duty_report.hpp"
#include "syncopt/report/life_figures.hpp"
#include "syncopt/report/life_report.hpp"
#include "syncopt/report/results_json.hpp"

namespace syncopt::apps {

int run_life(const CommonOptions& options, const DutyCliOptions& cli, std::optional<double> distance_km) {
  const cases::CaseSet set = load_cases(options);
  commands::LifeOptions o;
  o.duty.cycle = cli.cycle;
  o.duty.counts = cli.counts;
  o.duty.rule.accelerating_m_s2 = cli.accelerating_m_s2;
  o.duty.rule.decelerating_m_s2 = cli.decelerating_m_s2;
  if (distance_km) o.distance_m = *distance_km * 1e3;
  const commands::LifeResult r = commands::life(set, o);
  const nlohmann::json json = with_provenance(report::life_json(r), set);
  if (options.json) std::cout << json.dump(2) << "\n";
  else std::cout << report::life_text(r);
  if (!options.out_dir.empty()) {
    OutputFiles files(options.out_dir);
    files.add("life.json", json.dump(2) + "\n");
    files.add("life.txt", report::life_text(r));
    files.add("engagements.csv", report::duty_engagements_csv(r.duty));
    files.add("burst.csv", report::burst_csv(r));
    for (const report::Figure& f : report::life_figures(r)) files.add(f.name, f.content);
    say_written(files.commit(), options);
  }
  return kSuccess;
}

} // namespace syncopt::apps
