#include "report/dimensionless_maps.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "model/synchroniser_laws.hpp"

namespace syncopt::report {
namespace {
constexpr double kDeg = model::kPi / 180.0;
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

std::vector<Figure> dimensionless_figures(const model::Case& d, const std::string& prefix, bool png) {
  const double ratio = d.chamfer.pitch_radius_m / d.cone.mean_radius_m;
  std::ostringstream script;
  std::vector<std::string> outputs;
  const double alpha = d.cone.angle_rad / kDeg, beta = d.chamfer.angle_rad / kDeg;
  const double pi_c = model::laws::pi_cone(d.cone), pi_i = model::laws::pi_index(d.chamfer, d.cone);
  std::vector<std::string> terms = {"svg size 700,450 dynamic"};
  if (png) terms.push_back("pngcairo size 700,450");
  for (const std::string& term : terms) {
    const std::string ext = term.rfind("svg", 0) == 0 ? "svg" : "png";
    const std::string c_name = prefix + "pi_c_map." + ext, i_name = prefix + "pi_i_map." + ext;
    outputs.push_back(c_name);
    outputs.push_back(i_name);
    script << "set terminal " << term << " noenhanced\nset datafile separator ','\nset grid\nset key outside right\n";
    script << "set output '" << c_name << "'\nset title 'Pi_C = n_c mu_C / sin(alpha), n_c = " << d.cone.count
           << "'\nset xlabel 'cone angle alpha [deg]'\nset ylabel 'Pi_C'\n";
    script << "set label 1 'design' at " << alpha << "," << pi_c << " offset 1,1\n";
    script << "plot for [j=0:10] 'pi_c.csv' using 1:($2 > 0.06 + 0.01*j - 1e-6 && $2 < 0.06 + 0.01*j + 1e-6 ? $3 : 1/0) every ::1 "
              "with lines title sprintf('mu_C = %.2f', 0.06 + 0.01*j), 1 with lines lw 3 dt 2 lc rgb 'red' title 'friction limit Pi_C = 1 (n_c = 1)', "
              "'-' using 1:2 with points pt 7 ps 2 lc rgb 'black' title 'design'\n"
           << alpha << "," << pi_c << "\ne\n";
    script << "unset label 1\nset output '" << i_name << "'\nset title 'Pi_I = k(beta, mu_I) R_I / R_C, R_I / R_C = " << ratio
           << "'\nset xlabel 'chamfer angle beta [deg]'\nset ylabel 'Pi_I'\n";
    script << "plot for [j=0:10] 'pi_i.csv' using 1:($2 > 0.01*j - 1e-6 && $2 < 0.01*j + 1e-6 ? $3 : 1/0) every ::1 "
              "with lines title sprintf('mu_I = %.2f', 0.01*j), "
           << pi_c << " with lines lw 3 dt 2 lc rgb 'red' title 'Pi_C of the design (blocking limit)', "
           << "'-' using 1:2 with points pt 7 ps 2 lc rgb 'black' title 'design'\n"
           << beta << "," << pi_i << "\ne\n";
  }
  // The two data files go in one directory: run_gnuplot takes one; put the Pi_I data inline.
  std::string s = script.str();
  const std::string csv_i = pi_index_csv(ratio);
  std::string inline_i = "$PII << EOD\n" + csv_i + "EOD\n";
  std::string::size_type pos;
  while ((pos = s.find("'pi_i.csv'")) != std::string::npos) s.replace(pos, 10, "$PII");
  return run_gnuplot(inline_i + s, "pi_c.csv", pi_cone_csv(d.cone.count), outputs);
}

} // namespace syncopt::report
