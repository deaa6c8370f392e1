#include <cmath>

#include "syncopt/constraints/closed_form.hpp"
#include "syncopt/constraints/names.hpp"

namespace syncopt::constraints {

ConstraintResult cone_pressure(const model::Case& c) {
  // (M41): the largest sleeve force the actuator gives, P_IN A_S, pressing a blocked ring: what the
  // lining must carry (the simulated peak reaches it in every blocked engagement).
  const double sin_a = std::sin(c.cone.angle_rad);
  const double area_m2 = 2.0 * model::kPi * c.cone.mean_radius_m * c.cone.face_width_m;
  ConstraintResult r;
  r.name = names::kConePressure;
  r.value = c.actuator.hydraulic_force_limit_n() / (area_m2 * sin_a) * 1e-6;
  r.limit = c.requirements.max_cone_pressure_pa * 1e-6;
  r.unit = "N/mm^2";
  r.margin = margin_of(r.value, r.limit);
  r.detail = "P_IN A_S / (2 pi R_C w_cone sin(alpha)), the lining's contact pressure at full force";
  Gradient g;
  g[DesignVariable::ConeAngle] = r.value * std::cos(c.cone.angle_rad) / sin_a / r.limit;
  g[DesignVariable::ConeRadius] = r.value / c.cone.mean_radius_m / r.limit;
  r.gradient = g;
  return r;
}

} // namespace syncopt::constraints
