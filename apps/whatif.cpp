// `syncopt whatif --oil-temp C [...]`: the checks and simulations of every gear at other oil
// temperatures beside the nominal one, what flips, each failing gear's nearest feasible designs
// at that temperature (design/nearest_fix) and what its drag must give.

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "apps/commands.hpp"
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
  struct Cell {
    constraints::GearAssessment a;
    std::vector<design::DesignFix> fixes;
  };
  std::vector<Cell> cells(gears.size() * all_c.size());
  Progress bar(options, "whatif", cells.size(), "gears and temperatures assessed");
  parallel::run_parallel(cells.size(), options.threads, [&](std::size_t i) {
    const model::Case& c = *gears[i / all_c.size()];
    const double t_k = all_c[i % all_c.size()] + model::kCelsiusToKelvin;
    const auto map = model::drag_map(c, {t_k}, c.requirements.map_speeds);
    cells[i].a = constraints::assess_design(c, map, t_k);
    if (!cells[i].a.feasible) { // the nearest feasible design at this temperature, over its drag map
      model::Case at_t = constraints::at_operating_point(c, c.operating.engine_speed_rad_s, t_k);
      at_t.requirements.oil_temperatures_k = {t_k};
      optim::SolverOptions search;
      search.max_evaluations = 200;
      cells[i].fixes = design::smallest_fixes(at_t, c.requirements.check_alignments, search);
    }
    std::ostringstream note;
    note << "gear " << c.gear.number << " at " << all_c[i % all_c.size()] << " degC done";
    bar.advance(1, note.str());
  });
  bar.finish();
  bool all_feasible = true;
  for (std::size_t g = 0; g < gears.size(); ++g) {
    const model::Case* c = gears[g];
    nlohmann::json by_t = nlohmann::json::array();
    nlohmann::json fixes_json = nlohmann::json::array();
    std::vector<std::string> nominal_failed;
    text << "\ngear " << c->gear.number << " (design shift " << c->operating.previous_gear << "-" << c->gear.number << ")\n"
         << "  oil [C]   engaged [ms]   sync [ms]   outcome              failing constraints\n";
    for (std::size_t t = 0; t < all_c.size(); ++t) {
      const double t_c = all_c[t];
      const Cell& cell = cells[g * all_c.size() + t];
      const constraints::GearAssessment& a = cell.a;
      const auto& design = a.shifts.front().result;
      const std::vector<std::string> fails = design::failing_checks(a);
      if (t_c == nominal_c) nominal_failed = fails;
      all_feasible = all_feasible && a.feasible;
      std::vector<std::string> flipped;
      for (const auto& f : fails)
        if (std::find(nominal_failed.begin(), nominal_failed.end(), f) == nominal_failed.end()) flipped.push_back(f);
      std::ostringstream fail_text;
      for (size_t i = 0; i < fails.size(); ++i) fail_text << (i ? ", " : "") << fails[i];
      auto ms = [](const std::optional<double>& s) { // "-": not reached
        std::ostringstream os;
        if (s) os << std::fixed << std::setprecision(1) << *s * 1e3;
        else os << "-";
        return os.str();
      };
      text << std::fixed << std::setprecision(0) << std::setw(9) << t_c << std::setw(15) << ms(design.total_time_s) << std::setw(12)
           << ms(design.sync_time_s) << "   " << std::left << std::setw(21)
           << model::name_of(design.outcome) << (fails.empty() ? "none" : fail_text.str()) << std::right
           << std::defaultfloat << "\n";
      nlohmann::json entry = {{"oil_temp_c", t_c},
                              {"feasible", a.feasible},
                              {"outcome", model::name_of(design.outcome)},
                              {"engagement_time_s", number_or_null(design.total_time_s)},
                              {"sync_time_s", number_or_null(design.sync_time_s)},
                              {"failing", fails},
                              {"flipped", flipped}};
      if (!a.feasible) {
        const bool several_gears = set.gears.size() > 1;
        bool any = false;
        for (const design::DesignFix& f : cell.fixes) {
          if (!f.feasible) continue;
          text << "      fix: " << report::fix_sentence(f, c->gear.number, several_gears) << "\n";
          any = true;
        }
        if (!any)
          text << "      fix: none in the bounds (all design variables together were searched; `syncopt prices` shows what stays "
                  "violated at the least violation)\n";
        const std::vector<design::DragRelief> relief = design::drag_relief(a);
        for (const std::string& line : report::relief_lines(relief)) text << "      drag: " << line << "\n";
        entry["fixes"] = report::fixes_json(cell.fixes, c->gear.number, several_gears);
        entry["drag_relief"] = report::relief_json(relief);
        for (const design::DesignFix& f : cell.fixes)
          if (f.feasible)
            fixes_json.push_back({{"oil_temp_c", t_c}, {"set", report::set_line(f, c->gear.number, several_gears)},
                                  {"engagement_time_s", number_or_null(f.recheck.engagement_time_s)}, {"scaled_distance", f.distance}});
      }
      by_t.push_back(entry);
    }
    gears_json.push_back({{"gear", c->gear.number}, {"by_temperature", by_t}, {"fixes", fixes_json}});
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
  (void)all_feasible;
  return kSuccess;
}

} // namespace syncopt::apps
