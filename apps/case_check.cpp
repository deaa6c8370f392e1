#include <iostream>

#include "syncopt/apps/commands.hpp"
#include "syncopt/cases/case_writer.hpp"

namespace syncopt::apps {

int run_case_check(const CommonOptions& options) {
  const cases::CaseSet set = load_cases(options);
  const nlohmann::json json = with_provenance(cases::case_set_to_json(set), set);
  if (options.json) {
    std::cout << json.dump(2) << "\n";
  } else {
    std::cout << "case " << set.source << ": valid, " << set.gears.size() << " gear(s), default gear "
              << set.default_gear << "\n";
    if (!set.name.empty()) std::cout << "name: " << set.name << "\n";
    for (const model::Case& c : set.gears) std::cout << "\n== gear " << c.gear.number << " ==\n" << cases::case_to_text(c);
  }
  if (!options.out_dir.empty()) {
    OutputFiles files(options.out_dir);
    files.add("case.json", json.dump(2) + "\n");
    for (const model::Case& c : set.gears)
      files.add("gear" + std::to_string(c.gear.number) + ".toml", cases::case_to_toml(c));
    say_written(files.commit(), options);
  }
  return kSuccess;
}

} // namespace syncopt::apps
