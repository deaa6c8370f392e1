#include "constraints/constraint.hpp"

namespace syncopt::constraints {

DesignVariables design_of(const model::Case& c) {
  return {c.cone.angle_rad, c.cone.mean_radius_m, c.chamfer.angle_rad, c.chamfer.pitch_radius_m};
}

model::Case with_design(model::Case c, const DesignVariables& x) {
  c.cone.angle_rad = x.cone_angle_rad;
  c.cone.mean_radius_m = x.cone_radius_m;
  c.chamfer.angle_rad = x.chamfer_angle_rad;
  c.chamfer.pitch_radius_m = x.chamfer_radius_m;
  return c;
}

} // namespace syncopt::constraints
