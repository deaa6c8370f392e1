// `syncopt prices`: commands::prices in the command line's words, its result printed as text or
// JSON and written with --out.

#include <iostream>

#include <nlohmann/json.hpp>

#include "syncopt/apps/commands.hpp"
#include "syncopt/apps/progress.hpp"
#include "syncopt/commands/prices.hpp"
#include "syncopt/report/prices_report.hpp"

namespace syncopt::apps {

int run_prices(const CommonOptions& options, const PricesOptions& o) {
  const cases::CaseSet set = load_cases(options);
  commands::PricesOptions typed;
  if (o.gear != "all") typed.gear = std::stoi(o.gear);
  typed.objective = design::choice_from<design::Objective>("objective", o.objective);
  typed.alignments = o.alignments;
  typed.max_evaluations = o.max_evaluations;
  std::optional<Progress> bar;
  const commands::PricesResult r = commands::prices(set, typed, counted_run(options, bar, "prices", "gears priced"));
  const nlohmann::json json = with_provenance(report::prices_json(r), set);
  if (options.json) std::cout << json.dump(2) << "\n";
  else std::cout << report::prices_text(r);
  if (!options.out_dir.empty()) {
    OutputFiles files(options.out_dir);
    files.add("prices.json", json.dump(2) + "\n");
    say_written(files.commit(), options);
  }
  return kSuccess;
}

} // namespace syncopt::apps
