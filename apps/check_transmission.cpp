// `syncopt check --transmission --cycle FILE`: commands::check_transmission in the command line's
// words: the matrix as text or JSON, and with --out the JSON and the cycle's engagements.

#include <iostream>

#include "syncopt/apps/commands.hpp"
#include "syncopt/apps/progress.hpp"
#include "syncopt/commands/transmission_check.hpp"
#include "syncopt/report/duty_report.hpp"
#include "syncopt/report/results_json.hpp"
#include "syncopt/report/transmission_report.hpp"

namespace syncopt::apps {

int run_check_transmission(const CommonOptions& options, const DutyCliOptions& cli, bool strict) {
  const cases::CaseSet set = load_cases(options);
  commands::TransmissionCheckOptions o;
  o.duty.cycle = cli.cycle;
  o.duty.rule.accelerating_m_s2 = cli.accelerating_m_s2;
  o.duty.rule.decelerating_m_s2 = cli.decelerating_m_s2;
  std::optional<Progress> bar;
  const commands::RunControl run = counted_run(options, bar, "check --transmission", "synchroniser sides judged over the cycle");
  const commands::TransmissionCheckResult r = commands::check_transmission(set, o, run);
  const nlohmann::json json = with_provenance(report::transmission_json(r), set);
  if (options.json) std::cout << json.dump(2) << "\n";
  else std::cout << report::transmission_text(r);
  if (!options.out_dir.empty()) {
    OutputFiles files(options.out_dir);
    files.add("transmission.json", json.dump(2) + "\n");
    files.add("engagements.csv", report::duty_engagements_csv(r.duty));
    say_written(files.commit(), options);
  }
  return strict && !r.feasible ? kResultFailed : kSuccess;
}

} // namespace syncopt::apps
