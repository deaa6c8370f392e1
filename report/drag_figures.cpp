#include "syncopt/report/drag_figures.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

#include "syncopt/constraints/closed_form.hpp"
#include "syncopt/model/oil.hpp"
#include "syncopt/report/colours.hpp"

namespace syncopt::report {
namespace {

std::string temperature_label(double t_c) {
  std::ostringstream os;
  os << (t_c < 0 ? "m" : "") << std::abs(t_c) << "C";
  return os.str();
}

} // namespace

model::DragBreakdown opposing_breakdown(const model::DragMapPoint& p) {
  const double s = p.initial_slip_rad_s < 0 ? -1.0 : 1.0; // the sign of the slip, as the map takes it
  model::DragBreakdown b = p.breakdown;
  for (double* c : {&b.clutch, &b.couette, &b.support_bearings, &b.intershaft_needles, &b.idler_needles, &b.churning, &b.windage})
    *c *= s;
  return b;
}

std::string dragmap_csv(const std::vector<model::DragMapPoint>& points) {
  std::ostringstream csv;
  csv << std::setprecision(9)
      << "gear,shift,engine_speed_rpm,oil_temp_c,t_d_nm,pi_d,previous_gear,idle_speed_rpm,initial_slip_rad_s,"
         "peak_slip_rad_s,end_t_d_nm,clutch_nm,couette_nm,support_bearings_nm,intershaft_needles_nm,idler_needles_nm,churning_nm,"
         "windage_nm,film_temp_c\n";
  const double rpm = model::kRpmPerRadS;
  for (const auto& p : points) {
    if (!p.valid) continue;
    const model::DragBreakdown b = opposing_breakdown(p);
    csv << p.gear << "," << (p.upshift ? "up" : "down") << "," << p.engine_rad_s * rpm << ","
        << p.oil_temperature_k - model::kCelsiusToKelvin << "," << p.peak_opposing_nm << "," << p.pi_d << ","
        << p.previous_gear << "," << p.idle_shaft_rad_s * rpm << "," << p.initial_slip_rad_s << "," << p.peak_slip_rad_s
        << "," << p.end_opposing_nm << "," << b.clutch << "," << b.couette << "," << b.support_bearings << ","
        << b.intershaft_needles << "," << b.idler_needles << "," << b.churning << "," << b.windage << ","
        << b.film_temperature_k - model::kCelsiusToKelvin << "\n";
  }
  return csv.str();
}

nlohmann::json dragmap_point_json(const model::DragMapPoint& p) {
  const double rpm = model::kRpmPerRadS;
  const model::DragBreakdown b = opposing_breakdown(p);
  return {{"gear", p.gear},
          {"shift", p.upshift ? "up" : "down"},
          {"previous_gear", p.previous_gear},
          {"engine_speed_rpm", p.engine_rad_s * rpm},
          {"oil_temp_c", p.oil_temperature_k - model::kCelsiusToKelvin},
          {"t_d_nm", p.peak_opposing_nm},
          {"pi_d", p.pi_d},
          {"end_t_d_nm", p.end_opposing_nm},
          {"idle_speed_rpm", p.idle_shaft_rad_s * rpm},
          {"initial_slip_rad_s", p.initial_slip_rad_s},
          {"peak_slip_rad_s", p.peak_slip_rad_s},
          {"breakdown",
           {{"clutch", b.clutch},
            {"couette", b.couette},
            {"support_bearings", b.support_bearings},
            {"intershaft_needles", b.intershaft_needles},
            {"idler_needles", b.idler_needles},
            {"churning", b.churning},
            {"windage", b.windage}}}};
}

// Figures of Pi_D against engine speed, every gear, one per direction and temperature
// (the paper's Figures 8 and 9).
std::vector<Figure> dragmap_figures(const std::string& csv, const std::vector<double>& temps_c,
                                    const std::vector<model::DragMapPoint>& points, const std::vector<model::Case>& gears) {
  // Each gear's binding capacity in Pi_D units (M25): T / (F_A R_C) with its own design.
  std::map<int, std::pair<double, std::string>> capacity;
  for (const model::Case& c : gears) {
    const double scale = c.actuator.design_force_n() * c.cone.mean_radius_m;
    const constraints::ConstraintResult sync = constraints::sync_capacity(c, {}), block = constraints::block_out(c, {});
    capacity[c.gear.number] = sync.limit <= block.limit ? std::make_pair(sync.limit / scale, std::string("T_C,max"))
                                                        : std::make_pair(block.limit / scale, std::string("T_B,max"));
  }
  std::string script;
  std::vector<std::string> outputs;
  const Canvas canvas{800, 560};
  const auto joined = [](const std::vector<int>& gears) {
    std::string out;
    for (int g : gears) out += (out.empty() ? "" : ", ") + std::to_string(g);
    return out;
  };
  for (double t_c : temps_c)
    for (const std::string dir : {"down", "up"}) {
      std::vector<int> gears; // those with a shift in this direction
      for (const auto& p : points)
        if (p.valid && p.upshift == (dir == "up") && std::find(gears.begin(), gears.end(), p.gear) == gears.end())
          gears.push_back(p.gear);
      std::sort(gears.begin(), gears.end());
      std::ostringstream title;
      title << "Dimensionless drag Pi_D of " << (dir == "down" ? "downshifts" : "upshifts") << " into gear" << (gears.size() == 1 ? " " : "s ")
            << joined(gears) << " at " << t_c << " degC oil, with each gear's synchronising limit";
      std::string plot = "plot ";
      for (int g : gears) {
        std::ostringstream filter;
        filter << "(stringcolumn(2) eq '" << dir << "' && abs($4 - " << t_c << ") < 1e-6 && $1 == " << g << " ? $6 : 1/0)";
        plot += std::string(g == gears.front() ? "" : ", ") + "'dragmap.csv' using 3:" + filter.str() + " every ::1 with linespoints pt 7 ps 0.4 lw 1.5 " +
                gear_colour(g) + " title 'gear " + std::to_string(g) + "'";
      }
      // Gears whose limits lie within 5 % share one line at the lowest of them (lines that close
      // would overprint); its legend gives the range.
      std::vector<int> by_limit;
      for (int g : gears)
        if (capacity.count(g)) by_limit.push_back(g);
      std::sort(by_limit.begin(), by_limit.end(), [&](int a, int b) { return capacity[a].first < capacity[b].first; });
      std::vector<std::vector<int>> groups;
      for (int g : by_limit)
        if (!groups.empty() && capacity[g].first <= 1.05 * capacity[groups.back().front()].first) groups.back().push_back(g);
        else groups.push_back({g});
      for (std::vector<int> shared : groups) {
        const double low = capacity[shared.front()].first, high = capacity[shared.back()].first;
        std::sort(shared.begin(), shared.end());
        std::string kinds;
        for (int g : shared)
          if (kinds.find(capacity[g].second) == std::string::npos) kinds += (kinds.empty() ? "" : ", ") + capacity[g].second;
        std::ostringstream value, line;
        value << std::setprecision(2) << std::fixed << low;
        if (high > low * 1.005) value << "-" << high;
        line << std::setprecision(9) << ", " << low << " with lines lw 2 dt 2 " << (shared.size() == 1 ? gear_colour(shared.front()) : "lc rgb '#000000'")
             << " title " << gnuplot_quote((shared.size() == 1 ? "gear " : "gears ") + joined(shared) + " limit (" + kinds + "), Pi_D " + value.str());
        plot += line.str();
      }
      const std::string stem = "pi_d_" + dir + "_" + temperature_label(t_c);
      for (const std::string ext : {"svg", "png"}) {
        outputs.push_back(stem + "." + ext);
        script += begin_figure(stem, ext, canvas) + "set datafile separator ','\nset grid\n" + std::string(kKeyBelow) + title_command(title.str(), canvas) +
                  "set xlabel 'engine speed [rpm]'\nset ylabel 'Pi_D = T_D / (F_A R_C)'\n" + plot + "\n";
      }
    }
  return run_gnuplot(script, "dragmap.csv", csv, outputs);
}

} // namespace syncopt::report
