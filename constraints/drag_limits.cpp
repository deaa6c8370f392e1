// sync_capacity, block_out and indexing: the design's torque capacities against the drag map.
// The map does not depend on the design, so the gradients come from the limits alone.

#include <cmath>

#include "syncopt/constraints/closed_form.hpp"
#include "syncopt/constraints/names.hpp"
#include "syncopt/model/oil.hpp"
#include "syncopt/model/synchroniser_laws.hpp"

namespace syncopt::constraints {
namespace {

WorstPoint point_of(const model::DragMapPoint& p) {
  WorstPoint w;
  w.previous_gear = p.previous_gear;
  w.upshift = p.upshift;
  w.engine_speed_rpm = p.engine_rad_s * model::kRpmPerRadS;
  w.oil_temp_c = p.oil_temperature_k - model::kCelsiusToKelvin;
  w.what = std::to_string(p.previous_gear) + "-" + std::to_string(p.gear) + (p.upshift ? " upshift" : " downshift");
  return w;
}

// The largest `value(p)` over the valid points of the map, with where it is; NaN when the map
// has no valid point (no idle equilibrium anywhere): nothing was shown to hold.
template <typename Value>
double worst_over(const std::vector<model::DragMapPoint>& map, Value value, std::optional<WorstPoint>& where) {
  double worst = std::nan("");
  bool any = false;
  for (const auto& p : map) {
    if (!p.valid) continue;
    const double v = value(p);
    if (!any || v > worst) worst = v, where = point_of(p), any = true;
  }
  return worst;
}

// A map without one valid point fails the constraint with its cause; it never passes.
void fail_without_valid_point(ConstraintResult& r, const std::vector<model::DragMapPoint>& map) {
  if (!std::isnan(r.value)) return;
  r.margin = -1;
  r.gradient = Gradient{};
  r.detail = map.empty() ? "the drag map has no points: nothing shows the drag stays within the limit"
                         : "no point of the drag map (" + std::to_string(map.size()) +
                               " points) has an idle equilibrium, so no drag along a synchronisation could be mapped: "
                               "a failure, not a pass (" + r.detail + ")";
}

// margin = (L - v) / L with L = (1 - m) capacity; d margin / d L = v / L^2.
ConstraintResult against_capacity(std::string_view name, double value, double capacity, double design_margin) {
  ConstraintResult r;
  r.name = name;
  r.unit = "N m";
  r.value = value;
  r.limit = (1.0 - design_margin) * capacity;
  r.margin = margin_of(r.value, r.limit);
  return r;
}

} // namespace

ConstraintResult sync_capacity(const model::Case& c, const std::vector<model::DragMapPoint>& map) {
  std::optional<WorstPoint> where;
  const double v = worst_over(map, [](const model::DragMapPoint& p) { return p.peak_opposing_nm; }, where);
  const double mu = c.cone.friction_dynamic * (1.0 - c.requirements.friction_scatter);
  const double t_c_max = model::laws::cone_lever_m(c.cone) * mu * c.actuator.hydraulic_force_limit_n();
  ConstraintResult r = against_capacity(names::kSyncCapacity, v, t_c_max, c.requirements.sync_margin);
  r.worst = where;
  r.detail = "largest opposing drag along any synchronisation of the map against T_C,max at low cone friction";
  const double g = v / (r.limit * r.limit); // d margin / d limit
  Gradient d;
  d[DesignVariable::ConeAngle] = -g * r.limit / std::tan(c.cone.angle_rad);
  d[DesignVariable::ConeRadius] = g * r.limit / c.cone.mean_radius_m;
  r.gradient = d;
  fail_without_valid_point(r, map);
  return r;
}

namespace {
ConstraintResult against_chamfer(const model::Case& c, std::string_view name, double v, double margin, std::string detail) {
  const double mu = c.chamfer.friction * (1.0 + c.requirements.friction_scatter); // friction resists the chamfer
  const double k = model::laws::chamfer_factor(c.chamfer.angle_rad, mu);
  const double force = c.actuator.hydraulic_force_limit_n() - c.losses.coulomb_force_n;
  ConstraintResult r = against_capacity(name, v, k * c.chamfer.pitch_radius_m * force, margin);
  r.detail = std::move(detail);
  const double g = v / (r.limit * r.limit);
  const double dk = chamfer_factor_derivative(c.chamfer.angle_rad, mu);
  Gradient d;
  d[DesignVariable::ChamferAngle] = g * r.limit * dk / k;
  d[DesignVariable::ChamferRadius] = g * r.limit / c.chamfer.pitch_radius_m;
  r.gradient = d;
  return r;
}
} // namespace

ConstraintResult block_out(const model::Case& c, const std::vector<model::DragMapPoint>& map) {
  std::optional<WorstPoint> where;
  const double v = worst_over(map, [](const model::DragMapPoint& p) { return p.end_opposing_nm; }, where);
  ConstraintResult r = against_chamfer(c, names::kBlockOut, v, c.requirements.block_out_margin,
                                       "drag opposing unblocking at synchronism against k R_I (P_IN A_S - F_c), high chamfer friction");
  r.worst = where;
  fail_without_valid_point(r, map);
  return r;
}

ConstraintResult indexing(const model::Case& c, const std::vector<model::DragMapPoint>& map) {
  std::optional<WorstPoint> where;
  const double v = worst_over(map, [](const model::DragMapPoint& p) { return std::abs(p.end_opposing_nm); }, where);
  ConstraintResult r = against_chamfer(c, names::kIndexing, v, c.requirements.indexing_margin,
                                       "|T_D| at synchronism (either flank) against T_I,max = k R_I (P_IN A_S - F_c), high chamfer friction");
  r.worst = where;
  fail_without_valid_point(r, map);
  return r;
}

} // namespace syncopt::constraints
