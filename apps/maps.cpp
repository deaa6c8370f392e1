#include <iostream>

#include <nlohmann/json.hpp>

#include "apps/commands.hpp"
#include "report/results_json.hpp"
#include "report/dimensionless_maps.hpp"
#include "report/drag_figures.hpp"
#include "model/oil.hpp"
#include "model/synchroniser_laws.hpp"

namespace syncopt::apps {

using namespace report; // figures, reports, interruption

int run_maps(const CommonOptions& options, int gear) {
  const cases::CaseSet set = load_cases(options);
  const model::Case& c = set.gear(gear > 0 ? gear : set.default_gear);
  const double ratio = c.chamfer.pitch_radius_m / c.cone.mean_radius_m;
  nlohmann::json json = with_provenance(maps_json(c), set);
  json["case"] = set.source;
  if (options.json) {
    std::cout << json.dump(2) << "\n";
  } else {
    std::cout << "gear " << c.gear.number << ": Pi_C = " << model::laws::pi_cone(c.cone) << ", Pi_I = "
              << model::laws::pi_index(c.chamfer, c.cone) << " (R_I / R_C = " << ratio << ")\n"
              << "maps: Pi_C over cone angle 6-10 deg x friction 0.06-0.16; Pi_I over chamfer angle 55-75 deg x friction 0-0.1 at the design's ratio"
              << (options.out_dir.empty() ? " (use --out DIR for the CSV and figures)" : "") << "\n";
  }
  if (!options.out_dir.empty()) {
    OutputFiles files(options.out_dir);
    files.add("pi_c.csv", pi_cone_csv(c.cone.count));
    // At the design's own radius ratio (the paper's Figure 7 is drawn at 1.2): the design's dot is
    // the Pi_I printed above, and the chart is the report's.
    files.add("pi_i.csv", pi_index_csv(ratio));
    for (const auto& f : dimensionless_figures(c, "", true)) files.add(f.name, f.content);
    files.add("maps.json", json.dump(2) + "\n");
    // Pi_D over engine speed for every gear of the case, beside the two maps.
    std::vector<model::DragMapPoint> points;
    for (const model::Case& g : set.gears) {
      const auto map = model::drag_map(g, g.requirements.oil_temperatures_k, g.requirements.map_speeds);
      points.insert(points.end(), map.begin(), map.end());
    }
    std::vector<double> temps_c;
    for (double t : c.requirements.oil_temperatures_k) temps_c.push_back(t - model::kCelsiusToKelvin);
    const std::string csv = dragmap_csv(points);
    files.add("pi_d.csv", csv);
    // Named by the gears they hold, so that they never pass for `dragmap --out`'s figures of
    // every gear at its own speeds: pi_d_gear4_down_40C.svg, pi_d_gears1-6_down_40C.svg.
    const std::string gears = set.gears.size() == 1 ? "gear" + std::to_string(set.gears.front().gear.number)
                                                    : "gears" + std::to_string(set.gears.front().gear.number) + "-" +
                                                          std::to_string(set.gears.back().gear.number);
    for (const auto& f : dragmap_figures(csv, temps_c, points, set.gears)) files.add("pi_d_" + gears + f.name.substr(4), f.content);
    say_written(files.commit(), options);
  }
  return kSuccess;
}

} // namespace syncopt::apps
