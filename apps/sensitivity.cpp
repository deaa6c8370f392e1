// `syncopt sensitivity`: for each gear's design, the derivative and elasticity of the objective
// and of every constraint margin with respect to the design variables and the uncertain
// parameters (design/sensitivity.hpp), ranked; gears in parallel.

#include <cmath>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "syncopt/apps/commands.hpp"
#include "syncopt/commands/sensitivity.hpp"
#include "syncopt/apps/progress.hpp"
#include "syncopt/report/results_json.hpp"
#include "syncopt/report/key_words.hpp"
#include "syncopt/report/sensitivity_report.hpp"
#include "syncopt/parallel/work_pool.hpp"
#include "syncopt/design/sensitivity.hpp"

namespace syncopt::apps {

using namespace report; // figures, reports, interruption

int run_sensitivity(const CommonOptions& options, const SensitivityOptions& o) {
  const cases::CaseSet set = load_cases(options);
  commands::SensitivityOptions typed;
  if (o.gear != "all") typed.gear = std::stoi(o.gear);
  typed.objective = design::choice_from<design::Objective>("objective", o.objective);
  typed.alignments = o.alignments;
  typed.relative_step = o.relative_step;
  std::optional<Progress> bar;
  const std::vector<design::GearSensitivity> results = commands::sensitivity(set, typed, counted_run(options, bar, "sensitivity", "gears")).gears;
  nlohmann::json list = nlohmann::json::array();
  for (const auto& g : results) list.push_back(sensitivity_json(g, o.relative_step));
  const nlohmann::json json = with_provenance({{"case", set.source}, {"objective", o.objective}, {"gears", list}}, set);
  if (options.json) {
    std::cout << json.dump(2) << "\n";
  } else {
    std::cout << "sensitivity, case " << set.source << " (central differences at " << o.relative_step
              << " of each value, error from a second step at twice it; margins of closed-form constraints analytic in the design variables)\n\n";
    for (const auto& g : results) std::cout << sensitivity_table(g) << "\n";
  }
  if (!options.out_dir.empty()) {
    OutputFiles files(options.out_dir);
    files.add("sensitivity.json", json.dump(2) + "\n");
    for (const auto& f : tornado_figures(results)) files.add(f.name, f.content);
    say_written(files.commit(), options);
  }
  return kSuccess;
}

} // namespace syncopt::apps
