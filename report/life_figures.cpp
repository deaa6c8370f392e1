#include "syncopt/report/life_figures.hpp"

#include <algorithm>
#include <sstream>

#include "syncopt/model/oil.hpp"
#include "syncopt/report/colours.hpp"

namespace syncopt::report {
namespace {

constexpr double kC = model::kCelsiusToKelvin;

// One life figure: gear lines over `data`, a dashed limit with its label, SVG and PNG.
struct LimitFigure {
  std::string stem, title, xlabel, ylabel;
  double y_low = 0, y_high = 0;
  double limit = 0;
  std::string limit_label;
};

std::vector<Figure> draw(const LimitFigure& f, const std::string& plot, const std::string& data) {
  std::ostringstream script;
  const Canvas canvas{900, 600};
  for (const std::string ext : {"svg", "png"})
    script << begin_figure(f.stem, ext, canvas) << "set grid\n" << kKeyBelow << title_command(f.title, canvas) << "set xlabel "
           << gnuplot_quote(f.xlabel) << "\nset ylabel " << gnuplot_quote(f.ylabel) << "\nset yrange [" << f.y_low << ":" << f.y_high << "]\n"
           << "set arrow from graph 0, first " << f.limit << " to graph 1, first " << f.limit << " nohead dt 2 lw 2 lc rgb '" << kFailColour << "'\n"
           << "set label " << gnuplot_quote(f.limit_label) << " at graph 0.02, first " << f.limit << " offset 0,0.7 font ',9'\n"
           << "plot " << plot << "\n";
  return run_gnuplot(script.str(), f.stem + ".dat", data, {f.stem + ".svg", f.stem + ".png"});
}

std::vector<Figure> reserve_figure(const commands::LifeResult& r) {
  std::ostringstream data, plot;
  int series = 0;
  double usable_mm = 0, top_mm = 0;
  const double km = r.distance_m / 1e3;
  for (const commands::GearLife& g : r.gears) {
    if (!g.lining) continue;
    // Linear in km (M53): the line from new to the distance judged.
    data << 0 << " " << 0 << "\n" << km << " " << g.lining->reserve_used_m * 1e3 << "\n\n\n";
    plot << (series ? ", " : "") << "'reserve_used.dat' index " << series << " with lines lw 2 " << gear_colour(g.gear) << " title "
         << gnuplot_quote("gear " + std::to_string(g.gear) + (g.lining->outlives() ? "" : " (wears out)"));
    ++series;
    usable_mm = std::max(usable_mm, g.lining->reserve_usable_m * 1e3);
    top_mm = std::max(top_mm, g.lining->reserve_used_m * 1e3);
  }
  if (series == 0) return {};
  return draw({"reserve_used", "Axial wear reserve used against distance, per gear (docs/model.md (M52)-(M53))", "distance [km]", "reserve used [mm]", 0,
               1.1 * std::max(usable_mm, top_mm), usable_mm, "usable reserve (new less least)"},
              plot.str(), data.str());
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
    plot << (series ? ", " : "") << "'burst_temperature.dat' index " << series << " with linespoints lw 2 pt 7 ps 0.6 " << gear_colour(g.gear) << " title "
         << gnuplot_quote("gear " + std::to_string(g.gear) +
                          (g.burst->temperatures.first_over ? " (passes at shift " + std::to_string(*g.burst->temperatures.first_over) + ")" : ""));
    ++series;
    limit_c = g.burst->limit_k - kC;
  }
  if (series == 0) return {};
  return draw({"burst_temperature", "Hot body's face at each shift of the burst, per gear (docs/model.md (M60))", "shift of the burst",
               "peak face temperature [degC]", low_c, high_c + 0.08 * (high_c - low_c), limit_c, "limit (lining.max_temperature_c)"},
              plot.str(), data.str());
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
