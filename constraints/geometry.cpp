#include <cmath>
#include <sstream>
#include <string>

#include "syncopt/constraints/closed_form.hpp"
#include "syncopt/constraints/names.hpp"

namespace syncopt::constraints {

namespace {

struct Term {
  std::string condition;
  std::string what;
  double value, limit; // value <= limit (upper) or limit <= value (lower)
  bool upper;
  Gradient dvalue;
  std::string unit;
};

} // namespace

double sleeve_travel_m(const model::Case& c) {
  const double tan_b = std::tan(c.chamfer.angle_rad);
  return c.sleeve.cone_contact_travel_m + c.chamfer.blocking_overlap_m / tan_b + c.sleeve.second_free_travel_m +
         (c.chamfer.gear_overlap_m - c.chamfer.tip_land_half_width_m) / tan_b + c.sleeve.final_travel_m;
}

double sleeve_travel_derivative(const model::Case& c) {
  const double tan_b = std::tan(c.chamfer.angle_rad);
  return -(c.chamfer.blocking_overlap_m + c.chamfer.gear_overlap_m - c.chamfer.tip_land_half_width_m) * (1.0 + tan_b * tan_b) /
         (tan_b * tan_b);
}

std::vector<ConstraintResult> geometry_terms(const model::Case& c) {
  const model::DesignBounds& b = c.bounds;
  const model::DesignVector x = model::design_of(c);
  const double rc = x[DesignVariable::ConeRadius];
  const double ratio = x[DesignVariable::ChamferRadius] / rc;
  const double dtravel_dbeta = sleeve_travel_derivative(c);
  Gradient dratio, dtravel;
  dratio[DesignVariable::ConeRadius] = -ratio / rc;
  dratio[DesignVariable::ChamferRadius] = 1 / rc;
  dtravel[DesignVariable::ChamferAngle] = dtravel_dbeta;
  std::vector<Term> terms = {{"radius_ratio_min", "R_I / R_C above its minimum", ratio, b.radius_ratio_min, false, dratio, ""},
                             {"radius_ratio_max", "R_I / R_C below its maximum", ratio, b.radius_ratio_max, true, dratio, ""}};
  for (const model::DesignVariableInfo& v : model::design_variables()) { // each variable inside its bounds
    Gradient unit;
    unit[v.id] = 1;
    const std::string condition(v.condition), quantity(v.si_quantity);
    terms.push_back({condition + "_min", quantity + " above its bound", x[v.id], b.min(v.id), false, unit, std::string(v.si_unit)});
    terms.push_back({condition + "_max", quantity + " below its bound", x[v.id], b.max(v.id), true, unit, std::string(v.si_unit)});
  }
  terms.push_back({"sleeve_travel", "sleeve travel within the package", sleeve_travel_m(c), b.max_sleeve_travel_m, true, dtravel, "m"});
  std::vector<ConstraintResult> out;
  for (const Term& t : terms) {
    // upper: (limit - value) / limit; lower: (value - limit) / limit.
    ConstraintResult r;
    r.name = names::kGeometry;
    r.margin = t.upper ? (t.limit - t.value) / t.limit : (t.value - t.limit) / t.limit;
    r.value = t.value;
    r.limit = t.limit;
    r.detail = t.what;
    r.condition = t.condition;
    r.unit = t.unit;
    Gradient g;
    for (std::size_t i = 0; i < model::kDesignVariableCount; ++i) g.d[i] = (t.upper ? -1.0 : 1.0) * t.dvalue[i] / t.limit;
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
  os << r.detail << " (R_I / R_C = " << ratio << ", sleeve travel " << sleeve_travel_m(c) * 1e3 << " mm)";
  r.detail = os.str();
  return r;
}

} // namespace syncopt::constraints
