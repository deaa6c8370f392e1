#include <cmath>

#include "syncopt/constraints/closed_form.hpp"
#include "syncopt/constraints/names.hpp"
#include "syncopt/model/synchroniser_laws.hpp"

namespace syncopt::constraints {

double chamfer_factor_derivative(double angle_rad, double mu) {
  const double t = std::tan(angle_rad);
  const double sec2 = 1.0 + t * t;
  return -(mu * mu + 1.0) / ((t + mu) * (t + mu)) * sec2;
}

ConstraintResult blocking(const model::Case& c) {
  // Both torques scale with F_N: T_B / T_C = k R_I sin(alpha) / (n_c mu_C R_C).
  const double low = 1.0 - c.requirements.friction_scatter;
  const double mu_c = c.cone.friction_dynamic * low;
  const double mu_i = c.chamfer.friction * low; // less chamfer friction, more blocking torque
  const double k = model::laws::chamfer_factor(c.chamfer.angle_rad, mu_i);
  const double a = c.cone.angle_rad, rc = c.cone.mean_radius_m, ri = c.chamfer.pitch_radius_m;
  ConstraintResult r;
  r.name = names::kBlocking;
  r.value = k * ri * std::sin(a) / (c.cone.count * mu_c * rc);
  r.limit = 1.0 - c.requirements.blocking_margin;
  r.margin = margin_of(r.value, r.limit);
  r.detail = "T_B / T_C = Pi_I / Pi_C at the low end of cone and chamfer friction";
  const double v = r.value;
  const double dk = chamfer_factor_derivative(c.chamfer.angle_rad, mu_i);
  Gradient g;
  g[DesignVariable::ConeAngle] = -v / std::tan(a) / r.limit;
  g[DesignVariable::ConeRadius] = v / rc / r.limit;
  g[DesignVariable::ChamferAngle] = -v * dk / k / r.limit;
  g[DesignVariable::ChamferRadius] = -v / ri / r.limit;
  r.gradient = g;
  return r;
}

} // namespace syncopt::constraints
