#include <cmath>

#include "syncopt/constraints/closed_form.hpp"
#include "syncopt/constraints/names.hpp"

namespace syncopt::constraints {

ConstraintResult cone_lock(const model::Case& c) {
  // At the nominal static friction, as model.md section 8 states it; the design margin covers
  // the scatter (docs/decisions.md).
  const double mu = c.cone.friction_static;
  const double sin_a = std::sin(c.cone.angle_rad);
  ConstraintResult r;
  r.name = names::kConeLock;
  r.value = mu / sin_a;
  r.limit = 1.0 - c.requirements.lock_margin;
  r.margin = margin_of(r.value, r.limit);
  r.detail = "mu_C,S / sin(alpha) (the cone must release)";
  const double dvalue_dalpha = -mu * std::cos(c.cone.angle_rad) / (sin_a * sin_a);
  Gradient g;
  g[DesignVariable::ConeAngle] = -dvalue_dalpha / r.limit;
  r.gradient = g;
  return r;
}

} // namespace syncopt::constraints
