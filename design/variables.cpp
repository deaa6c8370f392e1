#include "design/variables.hpp"

#include <algorithm>

#include "constraints/constraint.hpp"

namespace syncopt::design {
namespace {
constexpr double kDeg = model::kPi / 180.0;
constexpr double kDiameterMm = 0.5e-3; // m of radius per mm of diameter
} // namespace

std::vector<DesignVariable> geometry_variables(const model::Case& c) {
  const model::DesignBounds& b = c.bounds;
  auto variable = [](std::string name, std::string key, std::string unit, double lo_si, double hi_si, double si, double to_si) {
    return DesignVariable{std::move(name), std::move(key), std::move(unit), lo_si / to_si, hi_si / to_si,
                          std::clamp(si, lo_si, hi_si) / to_si, to_si};
  };
  return {variable("cone_angle_deg", "cone.angle_deg", "deg", b.cone_angle_min_rad, b.cone_angle_max_rad, c.cone.angle_rad, kDeg),
          variable("mean_cone_diameter_mm", "cone.mean_diameter_mm", "mm", b.cone_radius_min_m, b.cone_radius_max_m,
                   c.cone.mean_radius_m, kDiameterMm),
          variable("chamfer_angle_deg", "chamfer.angle_deg", "deg", b.chamfer_angle_min_rad, b.chamfer_angle_max_rad,
                   c.chamfer.angle_rad, kDeg),
          variable("chamfer_pitch_diameter_mm", "chamfer.pitch_diameter_mm", "mm", b.chamfer_radius_min_m, b.chamfer_radius_max_m,
                   c.chamfer.pitch_radius_m, kDiameterMm)};
}

model::Case with_geometry(const model::Case& c, const std::vector<double>& x) {
  return constraints::with_design(c, {x[0] * kDeg, x[1] * kDiameterMm, x[2] * kDeg, x[3] * kDiameterMm});
}

} // namespace syncopt::design
