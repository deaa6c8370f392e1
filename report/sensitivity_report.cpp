#include "syncopt/report/sensitivity_report.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "syncopt/report/key_words.hpp"

namespace syncopt::report {

std::string sensitivity_table(const design::GearSensitivity& g) {
  std::ostringstream os;
  os << "gear " << g.gear << ", objective " << design::name_of(g.objective) << " " << std::fixed << std::setprecision(2)
     << g.objective_s * 1e3 << " ms; ranked by |elasticity|\n"
     << "  key                            value         unit     d objective [ms/unit]   error     elasticity  most sensitive margin\n";
  for (const design::ParameterSensitivity& p : g.parameters) {
    const design::MarginDerivative* most = design::most_affected(p);
    std::ostringstream value, d, error, margin;
    value << std::setprecision(6) << p.value;
    d << std::scientific << std::setprecision(3) << p.d_objective * 1e3;
    error << std::scientific << std::setprecision(1) << p.error * 1e3;
    if (!most) margin << "none changes";
    else margin << most->constraint << " " << std::scientific << std::setprecision(2) << most->derivative << (most->analytic ? " (analytic)" : "");
    os << "  " << std::left << std::setw(30) << p.key << " " << std::setw(13) << value.str() << std::setw(8) << p.unit << std::right
       << std::setw(22) << d.str() << std::setw(10) << error.str() << std::fixed << std::setprecision(4) << std::setw(14)
       << p.elasticity << "  " << margin.str() << (p.one_sided ? " [one-sided]" : "") << "\n";
  }
  for (const design::ParameterSensitivity& p : g.parameters)
    if (p.unit == "degC")
      os << "  (" << p.key << ": elasticity against kelvin, " << std::fixed << std::setprecision(0) << p.value + 273.15
         << " K, so it ranks high; per degC read d objective: " << std::setprecision(3) << p.d_objective * 1e3 << " ms)\n";
  return os.str();
}

// A two-sided tornado per gear: the engagement time's change, to first order, when each key
// moves 10 % down and up (a temperature 10 degC, not 10 % of its kelvin), largest on top; the
// keys in the schema's words with their values and units.
std::vector<Figure> tornado_figures(const std::vector<design::GearSensitivity>& all) {
  std::vector<Figure> figures;
  for (const design::GearSensitivity& g : all) {
    struct Bar {
      std::string label;
      double change_ms; // at +step; the bar at -step is its negative
    };
    std::vector<Bar> bars;
    for (const design::ParameterSensitivity& p : g.parameters) {
      const bool temperature = p.unit == "degC";
      const double step = temperature ? 10.0 : 0.1 * std::abs(p.value);
      std::ostringstream label;
      label << std::setprecision(4) << report::key_meaning(p.key) << ", " << p.value << (p.unit.empty() ? "" : " " + p.unit);
      bars.push_back({label.str(), p.d_objective * step * 1e3});
    }
    std::stable_sort(bars.begin(), bars.end(), [](const Bar& a, const Bar& b) { return std::abs(a.change_ms) > std::abs(b.change_ms); });
    std::ostringstream data, tics;
    data << std::setprecision(10);
    const int n = static_cast<int>(bars.size());
    for (int i = 0; i < n; ++i) {
      const double y = n - 1 - i, up = bars[static_cast<std::size_t>(i)].change_ms;
      data << y << " " << -up << " " << up << "\n";
      std::string label = bars[static_cast<std::size_t>(i)].label; // a tic label is a format (% doubled) of 49 characters at most
      for (std::size_t at = label.find('%'); at != std::string::npos; at = label.find('%', at + 2)) label.insert(at, "%");
      if (label.size() > 49) label = label.substr(0, 46) + "...";
      tics << (i ? ", " : "") << gnuplot_quote(label) << " " << y;
    }
    const std::string stem = "tornado_gear" + std::to_string(g.gear);
    const Canvas canvas{900, 120 + 34 * std::max(n, 4)};
    constexpr double kTornadoLeftPx = 300; // room for the keys' words
    std::string script;
    for (const std::string ext : {"svg", "png"})
      script += begin_figure(stem, ext, canvas) +
                title_command("Gear " + std::to_string(g.gear) + ": change of the " + design::name_of(g.objective) +
                                  " engagement time when each key moves down and up (first order, from the derivatives)",
                              canvas, kTornadoLeftPx) +
                "set xlabel 'change of engagement time [ms], each key 10 % down and up (a temperature 10 degC)'\nset grid x\n" + std::string(kKeyBelow) +
                "set style fill solid 0.7 noborder\nset lmargin at screen " + std::to_string(kTornadoLeftPx / canvas.width_px) + "\nset ytics (" + tics.str() + ") font ',9'\n"
                "set yrange [-0.7:" + std::to_string(n) + "-0.3]\nset yzeroaxis lt -1\n"
                "plot '" + stem + ".dat' using (0.5*$2):1:(0.5*abs($2)):(0.35) with boxxyerror lc rgb '#0072b2' title 'key moved down', "
                "'' using (0.5*$3):1:(0.5*abs($3)):(0.35) with boxxyerror lc rgb '#e69f00' title 'key moved up'\nset lmargin -1\n";
    for (auto& f : run_gnuplot(script, stem + ".dat", data.str(), {stem + ".svg", stem + ".png"})) figures.push_back(std::move(f));
  }
  return figures;
}

} // namespace syncopt::report
