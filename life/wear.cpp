#include "syncopt/life/wear.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace syncopt::life {

std::vector<FrictionSurface> friction_surfaces(const model::Case& c) {
  const int n = std::max(c.cone.count, 1);
  const double step = c.lining.surface_step_m.value_or(0);
  std::vector<FrictionSurface> out(static_cast<std::size_t>(n));
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    FrictionSurface& s = out[static_cast<std::size_t>(i)];
    s.radius_m = c.cone.mean_radius_m + (i - 0.5 * (n - 1)) * step; // evenly about R_C: the stack's torque stays n_c mu F R_C / sin(alpha)
    s.area_m2 = 2 * M_PI * s.radius_m * c.cone.face_width_m;
    s.friction = c.cone.friction_dynamic;
    sum += s.friction * s.radius_m;
  }
  for (FrictionSurface& s : out) s.work_share = s.friction * s.radius_m / sum;
  return out;
}

WearRates wear_rates(const model::Case& c) {
  if (!c.lining.given()) throw std::invalid_argument("wear_rates: the case has no [lining]");
  WearRates out;
  const double k_e = *c.lining.wear_coefficient_m3_j;
  for (const FrictionSurface& s : friction_surfaces(c)) {
    const double depth = k_e * s.work_share / s.area_m2;
    out.depth_m_per_j.push_back(depth);
    // The surfaces are in series along the cone: each one's wear moves the outer ring that much
    // nearer the gear, depth / sin(alpha) axially.
    out.reserve_m_per_j += depth / std::sin(c.cone.angle_rad);
  }
  return out;
}

namespace {
void require_whole(const model::Case& c, const char* who) {
  if (!c.lining.given() || !c.lining.coating_thickness_m || !c.lining.reserve_new_m || !c.lining.reserve_min_m)
    throw std::invalid_argument(std::string(who) + ": the case has no whole [lining]");
}

double deepest_of(const WearRates& rates) {
  double deepest = 0;
  for (double d : rates.depth_m_per_j) deepest = std::max(deepest, d);
  return deepest;
}
} // namespace

WornOut worn_out(const model::Case& c) {
  require_whole(c, "worn_out");
  const WearRates rates = wear_rates(c);
  const double deepest_per_j = deepest_of(rates);
  const double to_reserve = (*c.lining.reserve_new_m - *c.lining.reserve_min_m) / rates.reserve_m_per_j;
  const double to_coating = *c.lining.coating_thickness_m / deepest_per_j;
  WornOut out;
  out.ends_by = to_coating < to_reserve ? LifeEnd::Coating : LifeEnd::Reserve;
  out.energy_j = std::min(to_reserve, to_coating);
  out.deepest_wear_m = deepest_per_j * out.energy_j;
  out.reserve_used_m = rates.reserve_m_per_j * out.energy_j;
  return out;
}

WornDesign worn_design(const model::Case& c) {
  WornDesign out;
  out.worn = worn_out(c);
  out.design = c;
  out.design.sleeve.cone_contact_travel_m += out.worn.reserve_used_m;
  out.design.sleeve.second_free_travel_m -= out.worn.reserve_used_m;
  out.teeth_reached = out.design.sleeve.second_free_travel_m < 0;
  if (out.teeth_reached) out.design.sleeve.second_free_travel_m = 0;
  const double h = out.worn.deepest_wear_m;
  out.design.cone.friction_static = worn_static_friction(c, h);
  out.design.cone.friction_dynamic += c.lining.dynamic_friction_change_per_m.value_or(0) * h;
  // A land between sloped grooves widens as its face wears down to where the groove is wider.
  out.design.cone.land_semi_width_m += h * std::tan(c.lining.groove_flank_angle_rad.value_or(0));
  return out;
}

double worn_static_friction(const model::Case& c, double wear_depth_m) {
  return c.cone.friction_static + c.lining.static_friction_rise_per_m.value_or(0) * wear_depth_m;
}

LiningLife lining_life(const model::Case& c, double friction_work_j_per_km, double distance_m) {
  require_whole(c, "lining_life");
  if (!(friction_work_j_per_km >= 0) || !std::isfinite(friction_work_j_per_km) || !(distance_m >= 0) || !std::isfinite(distance_m))
    throw std::invalid_argument("lining_life: the work per km and the distance must be finite and not negative");
  const WearRates rates = wear_rates(c);
  const double deepest_per_j = deepest_of(rates);
  LiningLife out;
  out.work_j_per_km = friction_work_j_per_km;
  out.distance_m = distance_m;
  out.energy_j = friction_work_j_per_km * distance_m / 1e3;
  out.reserve_used_m = rates.reserve_m_per_j * out.energy_j;
  out.reserve_left_m = *c.lining.reserve_new_m - out.reserve_used_m;
  out.reserve_usable_m = *c.lining.reserve_new_m - *c.lining.reserve_min_m;
  out.deepest_wear_m = deepest_per_j * out.energy_j;
  out.coating_left_m = *c.lining.coating_thickness_m - out.deepest_wear_m;
  constexpr double kForever = std::numeric_limits<double>::infinity();
  const double reserve_per_km = rates.reserve_m_per_j * friction_work_j_per_km;
  const double coating_per_km = deepest_per_j * friction_work_j_per_km;
  out.km_to_reserve = reserve_per_km > 0 ? (*c.lining.reserve_new_m - *c.lining.reserve_min_m) / reserve_per_km : kForever;
  out.km_to_coating = coating_per_km > 0 ? *c.lining.coating_thickness_m / coating_per_km : kForever;
  out.ends_by = out.km_to_coating < out.km_to_reserve ? LifeEnd::Coating : LifeEnd::Reserve;
  out.km_to_wear_out = std::min(out.km_to_reserve, out.km_to_coating);
  return out;
}

} // namespace syncopt::life
