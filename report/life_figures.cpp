#include "syncopt/report/life_figures.hpp"

#include <algorithm>
#include <sstream>

#include "syncopt/model/oil.hpp"
#include "syncopt/report/colours.hpp"

namespace syncopt::report {
namespace {

constexpr double kC = model::kCelsiusToKelvin;

std::vector<Figure> reserve_figure(const commands::LifeResult& r) {
  std::ostringstream data, plot;
  int series = 0;
  double usable_mm = 0, top_mm = 0;
  const double km = r.distance_m / 1e3;
  for (const commands::GearLife& g : r.gears) {
    if (!g.lining) continue;
    // Linear in km (M53): the line from new to the distance judged.
    data << 0 << " " << 0 << "\n" << km << " " << g.lining->reserve_used_m * 1e3 << "\n\n\n";
    plot << (series ? ", " : "") << "'reserve.dat' index " << series << " with lines lw 2 " << gear_colour(g.gear) << " title "
         << gnuplot_quote("gear " + std::to_string(g.gear) + (g.lining->outlives() ? "" : " (wears out)"));
    ++series;
    usable_mm = std::max(usable_mm, g.lining->reserve_usable_m * 1e3);
    top_mm = std::max(top_mm, g.lining->reserve_used_m * 1e3);
  }
  if (series == 0) return {};
  std::ostringstream limit;
  limit << "set arrow from graph 0, first " << usable_mm << " to graph 1, first " << usable_mm << " nohead dt 2 lw 2 lc rgb '" << kFailColour << "'\n"
        << "set label " << gnuplot_quote("usable reserve (new less least)") << " at graph 0.02, first " << usable_mm << " offset 0,0.7 font ',9'\n";
  std::string script;
  const Canvas canvas{900, 600};
  for (const std::string ext : {"svg", "png"})
    script += begin_figure("reserve_used", ext, canvas) + "set grid\n" + std::string(kKeyBelow) +
              title_command("Axial wear reserve used against distance, per gear (docs/model.md (M52)-(M53))", canvas) +
              "set xlabel 'distance [km]'\nset ylabel 'reserve used [mm]'\nset yrange [0:" + std::to_string(1.1 * std::max(usable_mm, top_mm)) + "]\n" + limit.str() + "plot " + plot.str() + "\n";
  return run_gnuplot(script, "reserve.dat", data.str(), {"reserve_used.svg", "reserve_used.png"});
}

std::vector<Figure> burst_figure(const commands::LifeResult& r) {
  std::ostringstream data, plot;
  int series = 0;
  double limit_c = 0, low_c = 1e9, high_c = -1e9;
  for (const commands::GearLife& g : r.gears) {
    if (!g.burst) continue;
    low_c = std::min(low_c, g.burst->oil_k - kC);
    high_c = std::max({high_c, g.burst->temperatures.peak_k - kC, g.burst->limit_k - kC});
    const std::vector<life::BurstShift>& shifts = g.burst->temperatures.shifts;
    for (std::size_t k = 0; k < shifts.size(); ++k) data << k + 1 << " " << shifts[k].peak_k - kC << "\n";
    data << "\n\n";
    plot << (series ? ", " : "") << "'burst.dat' index " << series << " with linespoints lw 2 pt 7 ps 0.6 " << gear_colour(g.gear) << " title "
         << gnuplot_quote("gear " + std::to_string(g.gear) +
                          (g.burst->temperatures.first_over ? " (passes at shift " + std::to_string(*g.burst->temperatures.first_over) + ")" : ""));
    ++series;
    limit_c = g.burst->limit_k - kC;
  }
  if (series == 0) return {};
  std::ostringstream limit;
  limit << "set arrow from graph 0, first " << limit_c << " to graph 1, first " << limit_c << " nohead dt 2 lw 2 lc rgb '" << kFailColour << "'\n"
        << "set label " << gnuplot_quote("limit (lining.max_temperature_c)") << " at graph 0.02, first " << limit_c << " offset 0,0.7 font ',9'\n";
  std::string script;
  const Canvas canvas{900, 600};
  for (const std::string ext : {"svg", "png"})
    script += begin_figure("burst_temperature", ext, canvas) + "set grid\n" + std::string(kKeyBelow) +
              title_command("Hot body's face at each shift of the burst, per gear (docs/model.md (M60))", canvas) +
              "set xlabel 'shift of the burst'\nset ylabel 'peak face temperature [degC]'\nset yrange [" + std::to_string(low_c) + ":" +
              std::to_string(high_c + 0.08 * (high_c - low_c)) + "]\n" + limit.str() + "plot " + plot.str() + "\n";
  return run_gnuplot(script, "burst.dat", data.str(), {"burst_temperature.svg", "burst_temperature.png"});
}

} // namespace

std::vector<Figure> life_figures(const commands::LifeResult& r) {
  std::vector<Figure> out = reserve_figure(r);
  for (Figure& f : burst_figure(r)) out.push_back(std::move(f));
  return out;
}

std::string burst_csv(const commands::LifeResult& r) {
  std::ostringstream os;
  os << "gear,shift,bulk_before_c,bulk_after_c,peak_c,limit_c\n";
  os.precision(10);
  for (const commands::GearLife& g : r.gears) {
    if (!g.burst) continue;
    const std::vector<life::BurstShift>& shifts = g.burst->temperatures.shifts;
    for (std::size_t k = 0; k < shifts.size(); ++k)
      os << g.gear << "," << k + 1 << "," << shifts[k].bulk_before_k - kC << "," << shifts[k].bulk_after_k - kC << "," << shifts[k].peak_k - kC << ","
         << g.burst->limit_k - kC << "\n";
  }
  return os.str();
}

} // namespace syncopt::report
