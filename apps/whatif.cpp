// `syncopt whatif --oil-temp C [...]`: the checks and simulations of every gear at other oil
// temperatures beside the nominal one, what flips, each failing gear's nearest feasible designs
// at that temperature (design/nearest_fix) and what its drag must give.

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "apps/commands.hpp"
#include "common/text.hpp"
#include "apps/progress.hpp"
#include "parallel/work_pool.hpp"
#include "constraints/assessment.hpp"
#include "design/nearest_fix.hpp"
#include "report/fixes.hpp"
#include "model/oil.hpp"

namespace syncopt::apps {

int run_whatif(const CommonOptions& options, const std::string& gear_choice, const std::vector<double>& temps_c) {
  const cases::CaseSet set = load_cases(options);
  const auto gears = selected_gears(set, gear_choice);
  const double nominal_c = gears.front()->oil.temperature_k - model::kCelsiusToKelvin;
  std::vector<double> all_c = {nominal_c};
  for (double t : temps_c)
    if (std::abs(t - nominal_c) > 1e-9) all_c.push_back(t);

  nlohmann::json gears_json = nlohmann::json::array();
  std::ostringstream text;
  text << "what if, case " << set.source << ": oil at";
  for (double t : all_c) text << " " << t << " degC" << (t == nominal_c ? " (nominal)" : "");
  text << "\n";
  // Every (gear, temperature) is independent: assessed, and its nearest fixes searched, on the
  // pool; the report below reads the results in order.
  std::vector<design::TemperatureCheck> cells(gears.size() * all_c.size());
  Progress bar(options, "whatif", cells.size(), "gears and temperatures assessed");
  parallel::run_parallel(cells.size(), options.threads, [&](std::size_t i) {
    const model::Case& c = *gears[i / all_c.size()];
    cells[i] = design::check_at_temperature(c, all_c[i % all_c.size()] + model::kCelsiusToKelvin);
    std::ostringstream note;
    note << "gear " << c.gear.number << " at " << all_c[i % all_c.size()] << " degC done";
    bar.advance(1, note.str());
  });
  bar.finish();
  const bool several_gears = set.gears.size() > 1;
  for (std::size_t g = 0; g < gears.size(); ++g) {
    const model::Case* c = gears[g];
    const std::vector<design::TemperatureCheck> checks(cells.begin() + static_cast<std::ptrdiff_t>(g * all_c.size()),
                                                       cells.begin() + static_cast<std::ptrdiff_t>((g + 1) * all_c.size()));
    const nlohmann::json gear_json = report::whatif_gear_json(*c, all_c, checks, several_gears);
    text << "\ngear " << c->gear.number << " (design shift " << c->operating.previous_gear << "-" << c->gear.number << ")\n"
         << "  oil [C]   engaged [ms]   sync [ms]   outcome              failing constraints\n";
    for (std::size_t t = 0; t < all_c.size(); ++t) {
      const nlohmann::json& entry = gear_json["by_temperature"][t];
      auto ms = [](const nlohmann::json& s) { // "-": not reached
        std::ostringstream os;
        if (s.is_number()) os << std::fixed << std::setprecision(1) << s.get<double>() * 1e3;
        else os << "-";
        return os.str();
      };
      const std::vector<std::string> fails = entry["failing"];
      text << std::fixed << std::setprecision(0) << std::setw(9) << all_c[t] << std::setw(15) << ms(entry["engagement_time_s"]) << std::setw(12)
           << ms(entry["sync_time_s"]) << "   " << std::left << std::setw(21) << entry["outcome"].get<std::string>()
           << (fails.empty() ? "none" : common::join(fails, ", ")) << std::right << std::defaultfloat << "\n";
      if (!checks[t].assessment.feasible) {
        bool any = false;
        for (const design::DesignFix& f : checks[t].fixes) {
          if (!f.feasible) continue;
          text << "      fix: " << report::fix_sentence(f, c->gear.number, several_gears) << "\n";
          any = true;
        }
        if (!any)
          text << "      fix: none in the bounds (all design variables together were searched; `syncopt prices` shows what stays "
                  "violated at the least violation)\n";
        for (const std::string& line : report::relief_lines(design::drag_relief(checks[t].assessment))) text << "      drag: " << line << "\n";
      }
    }
    gears_json.push_back(gear_json);
  }
  const nlohmann::json json = with_provenance({{"case", set.source}, {"temperatures_c", all_c}, {"gears", gears_json}}, set);
  if (options.json) std::cout << json.dump(2) << "\n";
  else std::cout << text.str();
  if (!options.out_dir.empty()) { // the same results as files: the report people read, the JSON scripts read
    OutputFiles files(options.out_dir);
    files.add("whatif.txt", text.str());
    files.add("whatif.json", json.dump(2) + "\n");
    say_written(files.commit(), options);
  }
  return kSuccess;
}

} // namespace syncopt::apps
