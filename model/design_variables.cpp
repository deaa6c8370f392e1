#include "syncopt/model/design_variables.hpp"

#include "syncopt/model/parameters.hpp"

namespace syncopt::model {
namespace {
constexpr double kPerDeg = kRadPerDeg;
constexpr double kRadiusPerDiameterMm = 0.5e-3;
constexpr bool kOpen = true, kClosed = false;
} // namespace

const std::array<DesignVariableInfo, kDesignVariableCount>& design_variables() {
  static const std::array<DesignVariableInfo, kDesignVariableCount> table = {{
      {DesignVariable::ConeAngle, "cone_angle_deg", "cone.angle_deg", "bounds.cone_angle_min_deg", "bounds.cone_angle_max_deg",
       "deg", kPerDeg, "rad", "alpha", "cone angle", "cone angle", "cone_angle", "cone half angle alpha", 1, kClosed, 45, 0.01, "alpha [deg]", 3,
       [](Case& c) -> double& { return c.cone.angle_rad; }},
      {DesignVariable::ConeRadius, "mean_cone_diameter_mm", "cone.mean_diameter_mm", "bounds.cone_diameter_min_mm",
       "bounds.cone_diameter_max_mm", "mm", kRadiusPerDiameterMm, "m", "R_C", "mean cone diameter", "cone radius", "cone_radius",
       "mean cone diameter 2 R_C", 0, kOpen, 1000, 0.1, "D_C [mm]", 2,
       [](Case& c) -> double& { return c.cone.mean_radius_m; }},
      {DesignVariable::ChamferAngle, "chamfer_angle_deg", "chamfer.angle_deg", "bounds.chamfer_angle_min_deg",
       "bounds.chamfer_angle_max_deg", "deg", kPerDeg, "rad", "beta", "chamfer angle", "chamfer angle", "chamfer_angle",
       "chamfer roof half-angle beta", 10, kClosed, 85, 0.01, "beta [deg]", 3,
       [](Case& c) -> double& { return c.chamfer.angle_rad; }},
      {DesignVariable::ChamferRadius, "chamfer_pitch_diameter_mm", "chamfer.pitch_diameter_mm", "bounds.chamfer_pitch_diameter_min_mm",
       "bounds.chamfer_pitch_diameter_max_mm", "mm", kRadiusPerDiameterMm, "m", "R_I", "chamfer pitch diameter", "chamfer radius",
       "chamfer_radius", "chamfer pitch diameter 2 R_I", 0, kOpen, 1000, 0.1, "D_I [mm]", 2,
       [](Case& c) -> double& { return c.chamfer.pitch_radius_m; }},
  }};
  return table;
}

double value_si(const Case& c, DesignVariable v) { return info_of(v).si(const_cast<Case&>(c)); }

DesignVector DesignVector::from_units(const std::vector<double>& x) {
  DesignVector out;
  for (const DesignVariableInfo& v : design_variables()) out[v.id] = x.at(index_of(v.id)) * v.si_per_unit;
  return out;
}

DesignVector design_of(const Case& c) {
  DesignVector x;
  for (const DesignVariableInfo& v : design_variables()) x[v.id] = value_si(c, v.id);
  return x;
}

Case with_design(Case c, const DesignVector& x) {
  for (const DesignVariableInfo& v : design_variables()) v.si(c) = x[v.id];
  return c;
}

} // namespace syncopt::model
