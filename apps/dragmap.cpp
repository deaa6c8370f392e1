#include <algorithm>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <map>
#include <sstream>

#include "syncopt/apps/commands.hpp"
#include "syncopt/commands/drag_map.hpp"
#include "syncopt/apps/progress.hpp"
#include "syncopt/report/drag_figures.hpp"
#include "syncopt/report/engagement_report.hpp"
#include "syncopt/parallel/work_pool.hpp"
#include "syncopt/model/drag_map.hpp"
#include "syncopt/model/oil.hpp"

namespace syncopt::apps {

using namespace report; // figures, reports, interruption
int run_dragmap(const CommonOptions& options, const std::string& gear_choice, const std::vector<double>& temps_c_in,
                int speed_count) {
  const cases::CaseSet set = load_cases(options);
  commands::DragMapOptions o;
  if (gear_choice != "all") o.gear = std::stoi(gear_choice);
  o.oil_temps_c = temps_c_in;
  o.speeds = speed_count;
  std::optional<Progress> bar;
  // A single-gear case still maps every gear's shift into that gear: its transmission is whole.
  const commands::DragMapResult r = commands::drag_map(set, o, counted_run(options, bar, "dragmap", "gears mapped"));
  const std::vector<double>& temps_c = r.temperatures_c;
  const std::vector<model::DragMapPoint>& points = r.points;
  const std::vector<int>& numbers = r.gears;

  nlohmann::json list = nlohmann::json::array();
  const double rpm = model::kRpmPerRadS;
  for (const auto& p : points) {
    if (!p.valid) {
      std::cerr << "syncopt: warning: gear " << p.gear << " from " << p.previous_gear << " at " << p.engine_rad_s * rpm
                << " rpm has no idle equilibrium; left out\n";
      continue;
    }
    list.push_back(dragmap_point_json(p));
  }
  const std::string csv = dragmap_csv(points);

  if (options.json) {
    std::cout << with_provenance({{"case", set.source}, {"points", list}}, set).dump(2) << "\n";
  } else {
    std::cout << "drag map, case " << set.source << ": peak drag opposing synchronisation (T_D > 0 opposes), "
              << speed_count << " engine speeds from idle to maximum\n\n";
    std::cout << "gear  oil [C]   down: T_D [N m] at rpm    Pi_D     up: T_D [N m] at rpm    Pi_D\n";
    for (int g : numbers)
      for (double t_c : temps_c) {
        std::cout << std::setw(4) << g << std::setw(9) << t_c;
        for (bool up : {false, true}) {
          const model::DragMapPoint* worst = nullptr;
          for (const auto& p : points)
            if (p.valid && p.gear == g && p.upshift == up && std::abs(p.oil_temperature_k - t_c - model::kCelsiusToKelvin) < 1e-9 &&
                (!worst || p.peak_opposing_nm > worst->peak_opposing_nm))
              worst = &p;
          if (worst)
            std::cout << std::fixed << std::setprecision(2) << std::setw(15) << worst->peak_opposing_nm << std::setprecision(0)
                      << std::setw(8) << worst->engine_rad_s * rpm << std::setprecision(3) << std::setw(9) << worst->pi_d;
          else
            std::cout << std::setw(32) << "-";
          std::cout << "   ";
        }
        std::cout << std::defaultfloat << std::setprecision(6) << "\n";
      }
  }
  if (!options.out_dir.empty()) {
    OutputFiles files(options.out_dir);
    files.add("dragmap.csv", csv);
    files.add("dragmap.json", with_provenance({{"case", set.source}, {"points", list}}, set).dump(2) + "\n");
    if (!options.quiet) std::cerr << "plotting with gnuplot...\n";
    const auto figures = dragmap_figures(csv, temps_c, points, set.gears);
    for (const auto& f : figures) files.add(f.name, f.content);
    say_written(files.commit(), options);
  }
  return kSuccess;
}

} // namespace syncopt::apps
