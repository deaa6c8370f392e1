#pragma once
// The paper's dimensionless torque maps (Figures 6 and 7): Pi_C over cone angle and friction,
// Pi_I over chamfer angle and friction at a radius ratio, with the design point marked.

#include <string>
#include <vector>

#include "syncopt/report/engagement_report.hpp"
#include "syncopt/model/parameters.hpp"

namespace syncopt::report {

/// Pi_C = n_c mu_C / sin(alpha): alpha 6-10 deg x mu_C 0.06-0.16 (n_c of the design).
std::string pi_cone_csv(int cone_count);
/// Pi_I = k(beta, mu_I) R_I / R_C: beta 55-75 deg x mu_I 0-0.1 at `radius_ratio` (the design's).
std::string pi_index_csv(double radius_ratio);

/// What the two charts draw of the design, each limit from its constraint module (cone_lock,
/// blocking), so a chart cannot disagree with `check`: the lock line n_c (1 - lock margin) in
/// Pi_C at the static friction cone_lock weighs, the blocking line (1 - margin) Pi_C,low in Pi_I
/// at the low-end frictions blocking weighs, and the design at those frictions.
struct ChartLimits {
  double lock_pi_c = 0;          ///< Pi_C at which cone_lock's margin is zero (static friction)
  double design_pi_c_static = 0; ///< n_c mu_C,S / sin(alpha): the design as cone_lock weighs it
  double design_pi_c_low = 0;    ///< n_c mu_C (1 - scatter) / sin(alpha): as blocking weighs it
  double blocking_pi_i = 0;      ///< Pi_I at which blocking's margin is zero (low-end chamfer friction)
  double design_pi_i_low = 0;    ///< Pi_I at the low-end chamfer friction: as blocking weighs it
  double design_pi_i_high = 0;   ///< at the high end (the friction-scatter box's top)
  double lock_margin = 0, blocking_margin = 0; ///< the modules' margins (same sign as the dots against the lines)
};
ChartLimits chart_limits(const model::Case& design);

/// Figures pi_c_map.{svg,png} and pi_i_map.{svg,png}, the friction-lock limit Pi_C = 1 drawn and
/// the design point (alpha, mu_C) and (beta, mu_I) marked. `prefix` names the files.
std::vector<Figure> dimensionless_figures(const model::Case& design, const std::string& prefix, bool png);

} // namespace syncopt::report
