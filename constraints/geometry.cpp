#include <cmath>
#include <sstream>

#include "constraints/closed_form.hpp"

namespace syncopt::constraints {

std::vector<ConstraintResult> geometry_terms(const model::Case& c) {
  const model::DesignBounds& b = c.bounds;
  const DesignVariables x = design_of(c);
  const double ratio = x.chamfer_radius_m / x.cone_radius_m;
  const double tan_b = std::tan(x.chamfer_angle_rad);
  const double travel = c.sleeve.cone_contact_travel_m + c.chamfer.blocking_overlap_m / tan_b + c.sleeve.second_free_travel_m +
                        (c.chamfer.gear_overlap_m - c.chamfer.tip_land_half_width_m) / tan_b + c.sleeve.final_travel_m;
  const double dtravel_dbeta = -(c.chamfer.blocking_overlap_m + c.chamfer.gear_overlap_m - c.chamfer.tip_land_half_width_m) *
                               (1.0 + tan_b * tan_b) / (tan_b * tan_b);
  struct Term {
    const char* condition;
    const char* what;
    double value, limit; // value <= limit (upper) or limit <= value (lower)
    bool upper;
    Gradient dvalue;
    const char* unit;
  };
  const Term terms[] = {
      {"radius_ratio_min", "R_I / R_C above its minimum", ratio, b.radius_ratio_min, false, {0, -ratio / x.cone_radius_m, 0, 1 / x.cone_radius_m}, ""},
      {"radius_ratio_max", "R_I / R_C below its maximum", ratio, b.radius_ratio_max, true, {0, -ratio / x.cone_radius_m, 0, 1 / x.cone_radius_m}, ""},
      {"cone_angle_min", "cone angle above its bound", x.cone_angle_rad, b.cone_angle_min_rad, false, {1, 0, 0, 0}, "rad"},
      {"cone_angle_max", "cone angle below its bound", x.cone_angle_rad, b.cone_angle_max_rad, true, {1, 0, 0, 0}, "rad"},
      {"cone_radius_min", "cone radius above its bound", x.cone_radius_m, b.cone_radius_min_m, false, {0, 1, 0, 0}, "m"},
      {"cone_radius_max", "cone radius below its bound", x.cone_radius_m, b.cone_radius_max_m, true, {0, 1, 0, 0}, "m"},
      {"chamfer_angle_min", "chamfer angle above its bound", x.chamfer_angle_rad, b.chamfer_angle_min_rad, false, {0, 0, 1, 0}, "rad"},
      {"chamfer_angle_max", "chamfer angle below its bound", x.chamfer_angle_rad, b.chamfer_angle_max_rad, true, {0, 0, 1, 0}, "rad"},
      {"chamfer_radius_min", "chamfer radius above its bound", x.chamfer_radius_m, b.chamfer_radius_min_m, false, {0, 0, 0, 1}, "m"},
      {"chamfer_radius_max", "chamfer radius below its bound", x.chamfer_radius_m, b.chamfer_radius_max_m, true, {0, 0, 0, 1}, "m"},
      {"sleeve_travel", "sleeve travel within the package", travel, b.max_sleeve_travel_m, true, {0, 0, dtravel_dbeta, 0}, "m"},
  };
  std::vector<ConstraintResult> out;
  for (const Term& t : terms) {
    // upper: (limit - value) / limit; lower: (value - limit) / limit.
    ConstraintResult r;
    r.name = "geometry";
    r.margin = t.upper ? (t.limit - t.value) / t.limit : (t.value - t.limit) / t.limit;
    r.value = t.value;
    r.limit = t.limit;
    r.detail = t.what;
    r.condition = t.condition;
    r.unit = t.unit;
    Gradient g{};
    for (int i = 0; i < kVariableCount; ++i) g[i] = (t.upper ? -1.0 : 1.0) * t.dvalue[i] / t.limit;
    r.gradient = g;
    out.push_back(r);
  }
  return out;
}

ConstraintResult geometry(const model::Case& c) {
  const std::vector<ConstraintResult> terms = geometry_terms(c);
  ConstraintResult r = terms.front();
  for (const ConstraintResult& t : terms)
    if (t.margin < r.margin) r = t;
  const double ratio = c.chamfer.pitch_radius_m / c.cone.mean_radius_m;
  std::ostringstream os;
  os << r.detail << " (R_I / R_C = " << ratio << ", sleeve travel " << terms.back().value * 1e3 << " mm)";
  r.detail = os.str();
  return r;
}

} // namespace syncopt::constraints
