#include "syncopt/report/window_figure.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace syncopt::report {

std::string window_line_colour(std::size_t k) {
  static const char* const kColours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000", "#999999"};
  return kColours[k % (sizeof kColours / sizeof kColours[0])];
}

std::string window_caption(const design::DesignWindow& w) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(2) << "Gear " << w.gear << ": design window in " << w.x.info->quantity << " (" << w.x.lower << "-"
     << w.x.upper << " " << w.x.unit() << ") and " << w.y.info->quantity << " (" << w.y.lower << "-" << w.y.upper << " " << w.y.unit()
     << "), the other design variables at the case's values: each condition's zero-margin line at its worst point (simulated "
        "conditions dashed, from a coarser grid), shaded where every condition holds ("
     << std::setprecision(1) << w.feasible_fraction * 100 << " % of the plane).";
  auto marker = [&](const char* what, const std::optional<design::WindowMarker>& m) {
    if (!m) return;
    os << " " << what << " (" << std::setprecision(2) << m->at[0] << ", " << m->at[1] << ")";
    if (m->time_s) os << ", " << std::setprecision(1) << *m->time_s * 1e3 << " ms";
    os << (m->feasible ? "." : ", infeasible.");
  };
  marker("The case's design", w.design);
  marker("The fastest design in the plane", w.optimum);
  marker("The nearest feasible design in the plane", w.fix);
  if (w.compared) marker(("The compared design " + w.compared_label).c_str(), w.compared);
  if (!w.violated_everywhere.empty()) {
    os << " Violated over the whole plane:";
    for (std::size_t i = 0; i < w.violated_everywhere.size(); ++i) os << (i ? ", " : " ") << w.violated_everywhere[i];
    os << " (another plane, or a change outside the geometry, is needed).";
  }
  return os.str();
}

std::vector<Figure> window_figures(const design::DesignWindow& w) {
  std::ostringstream data;
  data << std::setprecision(10);
  // index 0: the feasible region as one box per run of feasible grid points in a row (an image
  // would be a PNG inside the SVG: a data: request in the report)
  const double dx = (w.x.upper - w.x.lower) / (w.fine - 1), dy = (w.y.upper - w.y.lower) / (w.fine - 1);
  bool any_box = false;
  for (int j = 0; j < w.fine; ++j)
    for (int i = 0; i < w.fine;) {
      if (!w.feasible[static_cast<std::size_t>(j * w.fine + i)]) {
        ++i;
        continue;
      }
      int end = i;
      while (end + 1 < w.fine && w.feasible[static_cast<std::size_t>(j * w.fine + end + 1)]) ++end;
      const double x0 = std::max(w.x.lower, w.x_at(i) - dx / 2), x1 = std::min(w.x.upper, w.x_at(end) + dx / 2);
      const double y0 = std::max(w.y.lower, w.y_at(j) - dy / 2), y1 = std::min(w.y.upper, w.y_at(j) + dy / 2);
      data << 0.5 * (x0 + x1) << " " << 0.5 * (y0 + y1) << " " << 0.5 * (x1 - x0) << " " << 0.5 * (y1 - y0) << "\n";
      any_box = true;
      i = end + 1;
    }
  if (!any_box) data << "NaN NaN 0 0\n";
  int index = 1;
  std::ostringstream plot;
  plot << "plot 'window.dat' index 0 using 1:2:3:4 with boxxyerror fs solid 1.0 noborder lc rgb '#cfe8c8' title 'every condition holds'";
  for (std::size_t k = 0; k < w.boundaries.size(); ++k) {
    const design::WindowBoundary& b = w.boundaries[k];
    data << "\n\n";
    for (const auto& line : b.lines) {
      for (const design::PlanePoint& p : line) data << p[0] << " " << p[1] << "\n";
      data << "\n";
    }
    plot << ", 'window.dat' index " << index++ << " using 1:2 with lines lw 2.5 " << (b.simulated ? "dt 2 " : "") << "lc rgb '"
         << window_line_colour(k) << "' title " << gnuplot_quote(b.condition + (b.simulated ? " (simulated)" : "") + " = 0");
  }
  auto marker = [&](const std::optional<design::WindowMarker>& m, const std::string& what, const std::string& style) {
    if (!m) return;
    data << "\n\n" << m->at[0] << " " << m->at[1] << "\n";
    std::ostringstream title;
    title << what;
    if (m->time_s) title << ", " << std::fixed << std::setprecision(1) << *m->time_s * 1e3 << " ms";
    title << (m->feasible ? "" : ", infeasible");
    plot << ", 'window.dat' index " << index << " using 1:2 with points " << style << " title " << gnuplot_quote(title.str());
    // the marker's values under the cursor (an SVG <title>)
    std::ostringstream tip;
    tip << std::fixed << std::setprecision(2) << title.str() << ": " << w.x.info->quantity << " " << m->at[0] << " " << w.x.unit() << ", "
        << w.y.info->quantity << " " << m->at[1] << " " << w.y.unit();
    plot << ", 'window.dat' index " << index++ << " using 1:2:(" << gnuplot_quote(tip.str()) << ") with labels hypertext point pt 7 ps 0.1 notitle";
  };
  marker(w.design, w.design_label, "pt 7 ps 1.8 lc rgb '#000000'");
  marker(w.optimum, "fastest in this plane", "pt 9 ps 2.0 lc rgb '#0072B2'");
  marker(w.fix, "nearest feasible", "pt 5 ps 1.6 lc rgb '#D55E00'");
  marker(w.compared, w.compared_label + " (compared)", "pt 11 ps 2.0 lc rgb '#CC79A7'");

  const std::string stem = "window_gear" + std::to_string(w.gear);
  std::ostringstream title;
  title << "Gear " << w.gear << " design window (other variables as the case): "
        << std::fixed << std::setprecision(1) << w.feasible_fraction * 100 << " % feasible";
  std::string script;
  const Canvas canvas{900, 780};
  for (const std::string ext : {"svg", "png"}) {
    std::ostringstream s;
    s << std::setprecision(10) << begin_figure(stem, ext, canvas) << title_command(title.str(), canvas)
      << "set xlabel " << gnuplot_quote(std::string(w.x.info->quantity) + " " + std::string(w.x.info->symbol) + " [" + w.x.unit() + "]") << "\n"
      << "set ylabel " << gnuplot_quote(std::string(w.y.info->quantity) + " " + std::string(w.y.info->symbol) + " [" + w.y.unit() + "]") << "\n"
      << "set xrange [" << w.x.lower << ":" << w.x.upper << "]\nset yrange [" << w.y.lower << ":" << w.y.upper << "]\n"
      << "set grid front\n"
      << "set key below maxrows 5 font ',10'\n" << plot.str() << "\n";
    script += s.str();
  }
  return run_gnuplot(script, "window.dat", data.str(), {stem + ".svg", stem + ".png"});
}

} // namespace syncopt::report
