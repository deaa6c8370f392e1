#include "syncopt/report/dimensionless_maps.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "syncopt/constraints/closed_form.hpp"
#include "syncopt/model/synchroniser_laws.hpp"

namespace syncopt::report {
namespace {
constexpr double kDeg = model::kRadPerDeg;
}

std::string pi_cone_csv(int cone_count) {
  std::ostringstream os;
  os << std::setprecision(6) << "cone_angle_deg,cone_friction,pi_c\n";
  for (int i = 0; i <= 40; ++i) {
    const double a = 6.0 + 4.0 * i / 40;
    for (int j = 0; j <= 10; ++j) {
      const double mu = 0.06 + 0.01 * j;
      os << a << "," << mu << "," << cone_count * mu / std::sin(a * kDeg) << "\n";
    }
  }
  return os.str();
}

std::string pi_index_csv(double ratio) {
  std::ostringstream os;
  os << std::setprecision(6) << "chamfer_angle_deg,chamfer_friction,pi_i\n";
  for (int i = 0; i <= 40; ++i) {
    const double b = 55.0 + 20.0 * i / 40;
    for (int j = 0; j <= 10; ++j) {
      const double mu = 0.01 * j;
      os << b << "," << mu << "," << model::laws::chamfer_factor(b * kDeg, mu) * ratio << "\n";
    }
  }
  return os.str();
}

namespace {

// Eleven friction curves in colours that read on white (no yellow), the same in both maps.
const char* const kCurveColours =
    "set linetype 1 lc rgb '#1f77b4'\nset linetype 2 lc rgb '#ff7f0e'\nset linetype 3 lc rgb '#2ca02c'\n"
    "set linetype 4 lc rgb '#d62728'\nset linetype 5 lc rgb '#9467bd'\nset linetype 6 lc rgb '#8c564b'\n"
    "set linetype 7 lc rgb '#e377c2'\nset linetype 8 lc rgb '#7f7f7f'\nset linetype 9 lc rgb '#17becf'\n"
    "set linetype 10 lc rgb '#393b79'\nset linetype 11 lc rgb '#637939'\n";

// One gnuplot data block per friction value (two blank lines apart, selected with `index j`), so
// that each curve is drawn as one line: the CSVs are ordered by angle for people and scripts.
std::string friction_blocks(const std::string& name, double angle0, double angle_span, double mu0,
                            double (*value)(double angle_deg, double mu, const model::Case& d), const model::Case& d) {
  std::ostringstream os;
  os << std::setprecision(6) << name << " << EOD\n";
  for (int j = 0; j <= 10; ++j) {
    const double mu = mu0 + 0.01 * j;
    for (int i = 0; i <= 40; ++i) {
      const double angle = angle0 + angle_span * i / 40;
      os << angle << " " << mu << " " << value(angle, mu, d) << "\n";
    }
    os << "\n\n";
  }
  os << "EOD\n";
  return os.str();
}

double pi_c_at(double a, double mu, const model::Case& d) { return d.cone.count * mu / std::sin(a * kDeg); }
double pi_i_at(double b, double mu, const model::Case& d) {
  return model::laws::chamfer_factor(b * kDeg, mu) * d.chamfer.pitch_radius_m / d.cone.mean_radius_m;
}

} // namespace

ChartLimits chart_limits(const model::Case& d) {
  ChartLimits l;
  const constraints::ConstraintResult lock = constraints::cone_lock(d), block = constraints::blocking(d);
  const double low = 1 - d.requirements.friction_scatter, high = 1 + d.requirements.friction_scatter;
  l.design_pi_c_static = d.cone.count * d.cone.friction_static / std::sin(d.cone.angle_rad);
  // cone_lock's value is mu_C,S / sin(alpha): in Pi_C its limit scales by the same n_c.
  l.lock_pi_c = l.design_pi_c_static * lock.limit / lock.value;
  l.design_pi_c_low = model::laws::pi_cone(d.cone) * low;
  model::Chamfer low_chamfer = d.chamfer, high_chamfer = d.chamfer;
  low_chamfer.friction *= low;
  high_chamfer.friction *= high;
  l.design_pi_i_low = model::laws::pi_index(low_chamfer, d.cone);
  l.design_pi_i_high = model::laws::pi_index(high_chamfer, d.cone);
  // blocking's value is Pi_I,low / Pi_C,low: its limit in Pi_I at the same cone.
  l.blocking_pi_i = l.design_pi_i_low * block.limit / block.value;
  l.lock_margin = lock.margin;
  l.blocking_margin = block.margin;
  return l;
}

std::vector<Figure> dimensionless_figures(const model::Case& d, const std::string& prefix, bool png) {
  const double ratio = d.chamfer.pitch_radius_m / d.cone.mean_radius_m;
  std::ostringstream script;
  std::vector<std::string> outputs;
  const double alpha = d.cone.angle_rad / kDeg, beta = d.chamfer.angle_rad / kDeg;
  const double pi_c = model::laws::pi_cone(d.cone), pi_i = model::laws::pi_index(d.chamfer, d.cone);
  const ChartLimits l = chart_limits(d);
  script << friction_blocks("$PIC", 6.0, 4.0, 0.06, pi_c_at, d) << friction_blocks("$PII", 55.0, 20.0, 0.0, pi_i_at, d);
  const double scatter = d.requirements.friction_scatter;
  std::vector<std::string> exts = {"svg"};
  if (png) exts.push_back("png");
  const Canvas canvas{760, 560};
  for (const std::string& ext : exts) {
    const std::string c_name = prefix + "pi_c_map." + ext, i_name = prefix + "pi_i_map." + ext;
    outputs.push_back(c_name);
    outputs.push_back(i_name);
    script << "set grid front\nset key outside below center horizontal maxrows 4 font ',9'\n" << kCurveColours;
    // Feasible region shaded green below the limit, the failing one red above it.
    script << std::setprecision(10) << "set object 1 rect from graph 0, graph 0 to graph 1, first " << l.lock_pi_c
           << " behind fc rgb '#e3f2e3' fs solid 1.0 noborder\nset object 2 rect from graph 0, first " << l.lock_pi_c
           << " to graph 1, graph 1 behind fc rgb '#f9e0e0' fs solid 1.0 noborder\n"
           << "set label 1 'cone locks (mu_C,S / sin alpha >= 1 - lock margin)' at graph 0.98, first " << l.lock_pi_c
           << " right offset 0, 0.8 font ',9' tc rgb '#a00000' front\n"
           << "set label 2 'no lock: feasible' at graph 0.98, first " << l.lock_pi_c << " right offset 0, -0.8 font ',9' tc rgb '#1a6b1a' front\n";
    script << begin_figure(prefix + "pi_c_map", ext, canvas)
           << title_command("Cone design chart: Pi_C = n_c mu_C / sin(alpha), n_c = " + std::to_string(d.cone.count), canvas)
           << std::setprecision(3) << "set xlabel 'cone angle alpha [deg]'\nset ylabel 'Pi_C'\nset xtics 1\n";
    script << "plot for [j=0:10] $PIC index j using 1:3 with lines lw 1.5 title sprintf('mu_C %.2f', 0.06 + 0.01*j), "
           << std::setprecision(10) << l.lock_pi_c << " with lines lw 3 dt 2 lc rgb 'red' title " << gnuplot_quote(
                  "lock limit (cone_lock), Pi_C = n_c (1 - " + std::to_string(static_cast<int>(std::lround(d.requirements.lock_margin * 100))) + " %)")
           << ", '-' using 1:2:3:4:5:6 with boxxyerror fs empty lw 2 lc rgb 'black' title 'friction scatter the checks weigh: low dynamic (blocking) to static (cone_lock)', "
           << "'-' using 1:2 with points pt 7 ps 2 lc rgb 'black' title 'design, dynamic mu_C', "
           << "'-' using 1:2 with points pt 6 ps 2 lw 2 lc rgb 'black' title 'design, static mu_C,S (cone_lock)'\n"
           << alpha << " " << pi_c << " " << alpha - 0.06 << " " << alpha + 0.06 << " " << l.design_pi_c_low << " "
           << l.design_pi_c_static << "\ne\n" << alpha << " " << pi_c << "\ne\n" << alpha << " " << l.design_pi_c_static << "\ne\n";
    script << "unset object\nunset label\n";
    script << std::setprecision(10) << "set object 1 rect from graph 0, graph 0 to graph 1, first " << l.blocking_pi_i
           << " behind fc rgb '#e3f2e3' fs solid 1.0 noborder\nset object 2 rect from graph 0, first " << l.blocking_pi_i
           << " to graph 1, graph 1 behind fc rgb '#f9e0e0' fs solid 1.0 noborder\n"
           << "set label 1 'unblocks early (blocking margin below zero)' at graph 0.02, first " << l.blocking_pi_i
           << " left offset 0, 0.8 font ',9' tc rgb '#a00000' front\n"
           << "set label 2 'blocks: feasible' at graph 0.02, first " << l.blocking_pi_i << " left offset 0, -0.8 font ',9' tc rgb '#1a6b1a' front\n";
    std::ostringstream title;
    title << std::setprecision(3) << "Chamfer design chart: Pi_I = k(beta, mu_I) R_I / R_C at the design's R_I / R_C = " << ratio;
    script << begin_figure(prefix + "pi_i_map", ext, canvas) << title_command(title.str(), canvas)
           << std::setprecision(3) << "set xlabel 'chamfer angle beta [deg]'\nset ylabel 'Pi_I'\nset xtics 5\n";
    script << "plot for [j=0:10] $PII index j using 1:3 with lines lw 1.5 title sprintf('mu_I %.2f', 0.01*j), " << std::setprecision(10)
           << l.blocking_pi_i << " with lines lw 3 dt 2 lc rgb 'red' title 'blocking limit (blocking): (1 - margin) Pi_C at low cone friction', "
           << "'-' using 1:2:3:4:5:6 with boxxyerror fs empty lw 2 lc rgb 'black' title 'friction scatter of the chamfer, +-" << scatter * 100 << " %', "
           << "'-' using 1:2 with points pt 7 ps 2 lc rgb 'black' title 'design, low-end chamfer friction (blocking)', "
           << "'-' using 1:2 with points pt 6 ps 2 lw 2 lc rgb 'black' title 'design, nominal chamfer friction'\n"
           << beta << " " << pi_i << " " << beta - 0.3 << " " << beta + 0.3 << " " << l.design_pi_i_low << " " << l.design_pi_i_high << "\ne\n"
           << beta << " " << l.design_pi_i_low << "\ne\n" << beta << " " << pi_i << "\ne\n";
    script << "unset object\nunset label\n";
  }
  return run_gnuplot(script.str(), "pi_c.csv", pi_cone_csv(d.cone.count), outputs);
}

} // namespace syncopt::report
