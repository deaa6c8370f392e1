#pragma once
// The paper's dimensionless torque maps (Figures 6 and 7): Pi_C over cone angle and friction,
// Pi_I over chamfer angle and friction at a radius ratio, with the design point marked.

#include <string>
#include <vector>

#include "report/engagement_report.hpp"
#include "model/parameters.hpp"

namespace syncopt::report {

/// Pi_C = n_c mu_C / sin(alpha): alpha 6-10 deg x mu_C 0.06-0.16 (n_c of the design).
std::string pi_cone_csv(int cone_count);
/// Pi_I = k(beta, mu_I) R_I / R_C: beta 55-75 deg x mu_I 0-0.1 at `radius_ratio`.
std::string pi_index_csv(double radius_ratio);

/// Figures pi_c_map.{svg,png} and pi_i_map.{svg,png}, the friction-lock limit Pi_C = 1 drawn and
/// the design point (alpha, mu_C) and (beta, mu_I) marked. `prefix` names the files.
std::vector<Figure> dimensionless_figures(const model::Case& design, const std::string& prefix, bool png);

} // namespace syncopt::report
