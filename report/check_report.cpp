#include "syncopt/report/check_report.hpp"

#include "syncopt/report/fixes.hpp"

namespace syncopt::report {

nlohmann::json check_json(const commands::CheckResult& r) {
  nlohmann::json gears = nlohmann::json::array();
  for (const commands::CheckedGear& g : r.gears) gears.push_back(checked_gear_json(g.assessment, g.fixes, g.address, g.knobs));
  return {{"case", r.source}, {"feasible", r.feasible}, {"gears", gears}};
}

} // namespace syncopt::report
