#include <cmath>
#include <sstream>
#include <string>

#include "syncopt/constraints/closed_form.hpp"
#include "syncopt/constraints/names.hpp"

namespace syncopt::constraints {

namespace {

ConstraintResult term(std::string condition, std::string what, double value, double limit, bool upper, const Gradient& dvalue) {
  ConstraintResult r;
  r.name = names::kPackage;
  r.margin = upper ? (limit - value) / limit : (value - limit) / limit;
  r.value = value;
  r.limit = limit;
  r.unit = "m";
  r.detail = std::move(what);
  r.condition = std::move(condition);
  Gradient g;
  for (std::size_t i = 0; i < model::kDesignVariableCount; ++i) g.d[i] = (upper ? -1.0 : 1.0) * dvalue[i] / limit;
  r.gradient = g;
  return r;
}

} // namespace

std::vector<ConstraintResult> package_terms(const model::Case& c) {
  const model::PackageSpace& p = c.package;
  const model::Transmission& tr = c.transmission;
  const int gear = c.gear.number;
  // (M37): the sleeve's outer radius inside the room the input shaft across leaves.
  const double outer_room_m = tr.centre_distance_m(gear) - p.input_shaft_radius_m.at(tr.shaft_of(gear) - 1) - p.radial_clearance_m;
  Gradient d_outer;
  d_outer[DesignVariable::ChamferRadius] = 1;
  // (M39): the innermost of n_c nested cone layers above the idler's hub.
  Gradient d_inner;
  d_inner[DesignVariable::ConeRadius] = 1;
  // (M40): the side's travel and the cone's axial width within the side's room.
  Gradient d_axial;
  d_axial[DesignVariable::ChamferAngle] = sleeve_travel_derivative(c);
  d_axial[DesignVariable::ConeAngle] = -c.cone.face_width_m * std::sin(c.cone.angle_rad);
  return {
      term("package_outer_radius", "sleeve outer radius R_I + h_S within the room to the input shaft",
           c.chamfer.pitch_radius_m + p.sleeve_height_m, outer_room_m, true, d_outer),
      term("package_inner_radius", "innermost cone layer R_C - n_c t_c / 2 above the idler's hub",
           c.cone.mean_radius_m - c.cone.count * p.cone_layer_m / 2.0, p.gear_hub_radius_m, false, d_inner),
      term("package_axial", "sleeve travel and cone width within the side's axial room",
           sleeve_travel_m(c) + c.cone.face_width_m * std::cos(c.cone.angle_rad), p.side_length_m, true, d_axial),
  };
}

ConstraintResult package(const model::Case& c) {
  const std::vector<ConstraintResult> terms = package_terms(c);
  ConstraintResult r = terms.front();
  for (const ConstraintResult& t : terms)
    if (t.margin < r.margin) r = t;
  std::ostringstream os;
  os << r.detail << " (" << r.value * 1e3 << " mm against " << r.limit * 1e3 << " mm)";
  r.detail = os.str();
  return r;
}

} // namespace syncopt::constraints
