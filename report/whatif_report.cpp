#include "syncopt/report/whatif_report.hpp"

#include <iomanip>
#include <sstream>

#include "syncopt/common/text.hpp"
#include "syncopt/report/fixes.hpp"

namespace syncopt::report {

nlohmann::json whatif_json(const commands::WhatifResult& r) {
  nlohmann::json gears = nlohmann::json::array();
  for (const commands::WhatifGear& g : r.gears) gears.push_back(whatif_gear_json(*g.gear, r.temperatures_c, g.by_temperature, g.address));
  return {{"case", r.source}, {"temperatures_c", r.temperatures_c}, {"gears", gears}};
}

std::string whatif_text(const commands::WhatifResult& r) {
  std::ostringstream text;
  text << "what if, case " << r.source << ": oil at";
  for (std::size_t t = 0; t < r.temperatures_c.size(); ++t) text << " " << r.temperatures_c[t] << " degC" << (t == 0 ? " (nominal)" : "");
  text << "\n";
  auto ms = [](const std::optional<double>& s) { // "-": not reached
    std::ostringstream os;
    if (s) os << std::fixed << std::setprecision(1) << *s * 1e3;
    else os << "-";
    return os.str();
  };
  for (const commands::WhatifGear& g : r.gears) {
    const model::Case& c = *g.gear;
    text << "\ngear " << c.gear.number << " (design shift " << c.operating.previous_gear << "-" << c.gear.number << ")\n"
         << "  oil [C]   engaged [ms]   sync [ms]   outcome              failing constraints\n";
    for (std::size_t t = 0; t < r.temperatures_c.size(); ++t) {
      const design::TemperatureCheck& check = g.by_temperature[t];
      const model::EngagementResult& design_shift = check.assessment.shifts.front().result;
      const std::vector<std::string> fails = design::failing_checks(check.assessment);
      text << std::fixed << std::setprecision(0) << std::setw(9) << r.temperatures_c[t] << std::setw(15) << ms(design_shift.total_time_s)
           << std::setw(12) << ms(design_shift.sync_time_s) << "   " << std::left << std::setw(21) << model::name_of(design_shift.outcome)
           << (fails.empty() ? "none" : common::join(fails, ", ")) << std::right << std::defaultfloat << "\n";
      if (check.assessment.feasible) continue;
      bool any = false;
      for (const design::DesignFix& f : check.fixes) {
        if (!f.feasible) continue;
        const std::string note = shared_note(f, g.address);
        text << "      fix: " << fix_sentence(f, g.address) << (note.empty() ? "" : " (" + note + ")") << "\n";
        any = true;
      }
      if (!any)
        text << "      fix: none in the bounds (all design variables together were searched; `syncopt prices` shows what stays "
                "violated at the least violation)\n";
      for (const std::string& line : relief_lines(design::drag_relief(check.assessment))) text << "      drag: " << line << "\n";
    }
  }
  return text.str();
}

} // namespace syncopt::report
