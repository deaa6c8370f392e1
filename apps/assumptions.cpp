// `syncopt assumptions`: commands::assumptions in the command line's words (--range KEY=LOW:HIGH
// read into typed ranges), its result printed as text or JSON and written with --out.

#include <iostream>

#include <nlohmann/json.hpp>

#include "syncopt/apps/commands.hpp"
#include "syncopt/apps/progress.hpp"
#include "syncopt/cases/number_text.hpp"
#include "syncopt/commands/assumptions.hpp"
#include "syncopt/report/assumptions_report.hpp"

namespace syncopt::apps {

int run_assumptions(const CommonOptions& options, const AssumptionsOptions& o) {
  const cases::CaseSource source = case_source(options);
  commands::AssumptionsOptions typed;
  if (o.gear != "all") typed.gear = std::stoi(o.gear);
  typed.range_pct = o.range_pct;
  typed.alignments = o.alignments;
  for (const std::string& text : o.ranges) {
    const auto eq = text.find('='), colon = text.rfind(':');
    double low = 0, high = 0;
    const cases::NumberRule any{-1e300, 1e300, ""};
    if (eq == std::string::npos || colon == std::string::npos || colon < eq ||
        !cases::check_number("--range", text.substr(eq + 1, colon - eq - 1), any, &low).empty() ||
        !cases::check_number("--range", text.substr(colon + 1), any, &high).empty())
      throw common::InputError("", "--range '" + text + "': give KEY=LOW:HIGH, two finite numbers in the key's file unit");
    typed.ranges.push_back({text.substr(0, eq), low, high});
  }
  const std::string path = options.case_path.empty() ? cases::default_case_path().string() : options.case_path;
  std::optional<Progress> bar;
  const commands::AssumptionsResult r =
      commands::assumptions(source, options.sets, path, typed, counted_run(options, bar, "assumptions", "evaluations"));
  if (bar) bar->finish();
  const cases::CaseSet set = source.resolve(options.sets);
  const nlohmann::json json = with_provenance(report::assumptions_json(r), set);
  const std::string text = report::assumptions_text(r);
  if (options.json) std::cout << json.dump(2) << "\n";
  else std::cout << text;
  if (!options.out_dir.empty()) {
    OutputFiles files(options.out_dir);
    files.add("assumptions.json", json.dump(2) + "\n");
    files.add("assumptions.txt", text);
    say_written(files.commit(), options);
  }
  return kSuccess;
}

} // namespace syncopt::apps
