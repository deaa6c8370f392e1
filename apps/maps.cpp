// `syncopt maps`: commands::maps in the command line's words: the design point as text or JSON,
// and with --out the maps' CSV and figures and every gear's Pi_D.

#include <iostream>

#include <nlohmann/json.hpp>

#include "syncopt/apps/commands.hpp"
#include "syncopt/commands/maps.hpp"
#include "syncopt/model/oil.hpp"
#include "syncopt/report/dimensionless_maps.hpp"
#include "syncopt/report/drag_figures.hpp"
#include "syncopt/report/results_json.hpp"

namespace syncopt::apps {

int run_maps(const CommonOptions& options, int gear) {
  const cases::CaseSet set = load_cases(options);
  commands::MapsOptions o;
  if (gear > 0) o.gear = gear;
  o.drag_of_every_gear = !options.out_dir.empty(); // Pi_D goes only into the files
  const commands::MapsResult r = commands::maps(set, o);
  const model::Case& c = *r.gear;
  const nlohmann::json json = with_provenance(report::maps_json(r), set);
  if (options.json) {
    std::cout << json.dump(2) << "\n";
  } else {
    std::cout << "gear " << c.gear.number << ": Pi_C = " << r.pi_cone << ", Pi_I = " << r.pi_index << " (R_I / R_C = " << r.radius_ratio << ")\n"
              << "maps: Pi_C over cone angle 6-10 deg x friction 0.06-0.16; Pi_I over chamfer angle 55-75 deg x friction 0-0.1 at the design's ratio"
              << (options.out_dir.empty() ? " (use --out DIR for the CSV and figures)" : "") << "\n";
  }
  if (!options.out_dir.empty()) {
    OutputFiles files(options.out_dir);
    files.add("pi_c.csv", report::pi_cone_csv(c.cone.count));
    // At the design's own radius ratio (the paper's Figure 7 is drawn at 1.2): the design's dot is
    // the Pi_I printed above, and the chart is the report's.
    files.add("pi_i.csv", report::pi_index_csv(r.radius_ratio));
    for (const auto& f : report::dimensionless_figures(c, "", true)) files.add(f.name, f.content);
    files.add("maps.json", json.dump(2) + "\n");
    std::vector<double> temps_c;
    for (double t : c.requirements.oil_temperatures_k) temps_c.push_back(t - model::kCelsiusToKelvin);
    const std::string csv = report::dragmap_csv(r.drag_points);
    files.add("pi_d.csv", csv);
    // Named by the gears they hold, so that they never pass for `dragmap --out`'s figures of
    // every gear at its own speeds: pi_d_gear4_down_40C.svg, pi_d_gears1-6_down_40C.svg.
    const std::string gears = set.gears.size() == 1 ? "gear" + std::to_string(set.gears.front().gear.number)
                                                    : "gears" + std::to_string(set.gears.front().gear.number) + "-" +
                                                          std::to_string(set.gears.back().gear.number);
    for (const auto& f : report::dragmap_figures(csv, temps_c, r.drag_points, set.gears)) files.add("pi_d_" + gears + f.name.substr(4), f.content);
    say_written(files.commit(), options);
  }
  return kSuccess;
}

} // namespace syncopt::apps
