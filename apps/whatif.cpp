// `syncopt whatif --oil-temp C [...]`: commands::whatif in the command line's words, its result
// printed as text or JSON and written with --out.

#include <iostream>

#include <nlohmann/json.hpp>

#include "syncopt/apps/commands.hpp"
#include "syncopt/apps/progress.hpp"
#include "syncopt/commands/whatif.hpp"
#include "syncopt/report/whatif_report.hpp"

namespace syncopt::apps {

int run_whatif(const CommonOptions& options, const std::string& gear_choice, const std::vector<double>& temps_c) {
  const cases::CaseSet set = load_cases(options);
  commands::WhatifOptions o;
  if (gear_choice != "all") o.gear = std::stoi(gear_choice);
  o.oil_temps_c = temps_c;
  std::optional<Progress> bar;
  const commands::WhatifResult r = commands::whatif(set, o, counted_run(options, bar, "whatif", "gears and temperatures assessed"));
  const std::string text = report::whatif_text(r);
  const nlohmann::json json = with_provenance(report::whatif_json(r), set);
  if (options.json) std::cout << json.dump(2) << "\n";
  else std::cout << text;
  if (!options.out_dir.empty()) { // the same results as files: the report people read, the JSON scripts read
    OutputFiles files(options.out_dir);
    files.add("whatif.txt", text);
    files.add("whatif.json", json.dump(2) + "\n");
    say_written(files.commit(), options);
  }
  return kSuccess;
}

} // namespace syncopt::apps
