#include "syncopt/cases/case_relations.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <tuple>

#include "syncopt/cases/case_schema.hpp"
#include "syncopt/model/envelope_weights.hpp"

namespace syncopt::cases {
namespace {

using model::Case;
using Out = std::vector<Violation>;

std::string str(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

void friction_order(const Case& c, Out& out) {
  if (c.cone.friction_static < c.cone.friction_dynamic)
    out.push_back({"cone.friction_static", "static friction " + str(c.cone.friction_static) + " is below the dynamic friction " +
                                               str(c.cone.friction_dynamic) + "; accepted [cone.friction_dynamic, 1)", {}, {"cone.friction_dynamic"}});
}

void viscosity_order(const Case& c, Out& out) {
  if (c.oil.kinematic_viscosity_100c_m2_s >= c.oil.kinematic_viscosity_40c_m2_s)
    out.push_back({"oil.viscosity_100c_mm2_s", "viscosity at 100 degC must be below the viscosity at 40 degC", {}, {"oil.viscosity_40c_mm2_s"}});
}

void previous_gear_differs(const Case& c, Out& out) {
  if (c.operating.previous_gear == c.gear.number)
    out.push_back({"operating.previous_gear",
                   "the previous gear must differ from the gear being engaged (" + std::to_string(c.gear.number) + ")", {}, {"gear.number"}});
}

void tip_land_within_overlap(const Case& c, Out& out) {
  if (c.chamfer.tip_land_half_width_m >= c.chamfer.gear_overlap_m)
    out.push_back({"chamfer.tip_land_half_width_mm", "the tip land half-width must be below the gear chamfer overlap chamfer.gear_overlap_mm", {},
                   {"chamfer.gear_overlap_mm"}});
}

void overlap_within_half_pitch(const Case& c, Out& out) {
  const double half_pitch_m = model::kPi * c.chamfer.pitch_radius_m / c.chamfer.teeth;
  if (c.chamfer.gear_overlap_m >= half_pitch_m)
    out.push_back({"chamfer.gear_overlap_mm", "gear chamfer overlap must be below half the tooth pitch, " + str(half_pitch_m * 1e3) + " mm", {},
                   {"chamfer.pitch_diameter_mm", "chamfer.teeth"}});
}

void one_entry_per_gear(const Case& c, Out& out) {
  const std::size_t gears = c.transmission.gear_ratios.size();
  for (const char* path : {"transmission.final_drives", "transmission.gear_shaft", "transmission.idler_inertia_kgm2",
                           "transmission.idler_pitch_radius_mm", "transmission.idler_dipped"}) {
    Case copy = c;
    if (find_key(path)->numbers(copy).size() != gears)
      out.push_back({path, "must have one entry per gear, as transmission.gear_ratios (" + std::to_string(gears) + ")", {}});
  }
}

void gears_exist(const Case& c, Out& out) {
  const std::size_t gears = c.transmission.gear_ratios.size();
  for (const auto& [path, number] : {std::pair{"gear.number", c.gear.number}, std::pair{"operating.previous_gear", c.operating.previous_gear}})
    if (number > static_cast<int>(gears)) out.push_back({path, "the transmission has only " + std::to_string(gears) + " gears", {}});
}

void previous_gear_on_other_shaft(const Case& c, Out& out) {
  const model::Transmission& tr = c.transmission;
  const std::size_t shafts = tr.gear_shaft.size();
  if (c.gear.number <= static_cast<int>(shafts) && c.operating.previous_gear <= static_cast<int>(shafts) &&
      c.operating.previous_gear != c.gear.number && shafts == tr.gear_ratios.size() &&
      tr.shaft_of(c.gear.number) == tr.shaft_of(c.operating.previous_gear))
    out.push_back({"operating.previous_gear",
                   "gear " + std::to_string(c.operating.previous_gear) + " is on the same input shaft as gear " + std::to_string(c.gear.number) +
                       ": a DCT preselects on the other half",
                   {}});
}

void package_has_room(const Case& c, Out& out) {
  const model::Transmission& tr = c.transmission;
  const model::PackageSpace& p = c.package;
  if (p.input_shaft_radius_m.size() != 2) {
    out.push_back({"package.input_shaft_radius_mm", "must have one entry per input shaft (IS1, IS2): 2, got " +
                                                        std::to_string(p.input_shaft_radius_m.size()), {}});
    return;
  }
  const std::size_t gears = tr.gear_ratios.size();
  if (c.gear.number < 1 || c.gear.number > static_cast<int>(gears) || tr.gear_shaft.size() != gears ||
      tr.idler_pitch_radius_m.size() != gears)
    return; // reported by one_entry_per_gear / gears_exist
  const double room_m = tr.centre_distance_m(c.gear.number) - p.input_shaft_radius_m.at(tr.shaft_of(c.gear.number) - 1) -
                        p.radial_clearance_m - p.sleeve_height_m;
  if (room_m <= 0)
    out.push_back({"package.input_shaft_radius_mm",
                   "leaves no room for the sleeve of gear " + std::to_string(c.gear.number) + ": centre distance " +
                       str(tr.centre_distance_m(c.gear.number) * 1e3) + " mm less this radius, package.radial_clearance_mm and "
                       "package.sleeve_height_mm must stay positive",
                   {}, {"package.radial_clearance_mm", "package.sleeve_height_mm", "transmission.idler_pitch_radius_mm"}});
}

void outer_above_inner(const Case& c, Out& out) {
  const model::Transmission& tr = c.transmission;
  if (tr.couette_outer_radius_m <= tr.couette_inner_radius_m)
    out.push_back({"shafts.couette_outer_radius_mm", "must exceed shafts.couette_inner_radius_mm", {}, {"shafts.couette_inner_radius_mm"}});
  for (const auto& [pack, p] : {std::pair{"clutch1", &tr.clutch1}, std::pair{"clutch2", &tr.clutch2}})
    if (p->outer_radius_m <= p->inner_radius_m)
      out.push_back({std::string(pack) + ".outer_radius_mm", "must exceed " + std::string(pack) + ".inner_radius_mm", {},
                     {std::string(pack) + ".inner_radius_mm"}});
  if (tr.max_engine_speed_rad_s <= tr.idle_engine_speed_rad_s)
    out.push_back({"transmission.max_engine_speed_rpm", "must exceed transmission.idle_engine_speed_rpm", {}, {"transmission.idle_engine_speed_rpm"}});
}

void cold_point_pairs(const Case& c, Out& out) {
  if (c.oil.cold_point_k.has_value() != c.oil.kinematic_viscosity_cold_m2_s.has_value())
    out.push_back({"oil.cold_point_c", "oil.cold_point_c and oil.viscosity_cold_mm2_s go together (a Vogel fit needs both)", {}});
}

bool weights_fit(const model::OperatingEnvelope& env) {
  return (env.speed_weights.empty() || env.speed_weights.size() == env.engine_speeds_rad_s.size()) &&
         (env.temperature_weights.empty() || env.temperature_weights.size() == env.oil_temperatures_k.size());
}

void envelope_weights(const Case& c, Out& out) {
  const model::OperatingEnvelope& env = c.envelope;
  for (auto [weights, values, path, of] :
       {std::tuple{&env.speed_weights, &env.engine_speeds_rad_s, "envelope.speed_weights", "envelope.engine_speeds_rpm"},
        std::tuple{&env.temperature_weights, &env.oil_temperatures_k, "envelope.temp_weights", "envelope.oil_temps_c"}}) {
    if (!weights->empty() && weights->size() != values->size())
      out.push_back({path, "must have one entry per value of " + std::string(of) + " (" + std::to_string(values->size()) + ")", {}});
    else if (!weights->empty() && std::all_of(weights->begin(), weights->end(), [](double w) { return w == 0; }))
      out.push_back({path, "at least one weight must be positive", {}});
  }
}

void envelope_complete(const Case& c, Out& out) {
  const model::OperatingEnvelope& env = c.envelope;
  if (!env.empty() && env.oil_temperatures_k.empty())
    out.push_back({"envelope.oil_temps_c", "missing: an envelope (envelope.engine_speeds_rpm given) needs its oil temperatures", {}});
  if (env.empty() && !env.oil_temperatures_k.empty())
    out.push_back({"envelope.engine_speeds_rpm", "missing: an envelope (envelope.oil_temps_c given) needs its engine speeds", {}});
}

void envelope_weighs_something(const Case& c, Out& out) {
  const std::size_t gears = c.transmission.gear_ratios.size();
  if (weights_fit(c.envelope) && gears == c.transmission.gear_shaft.size() && c.gear.number <= static_cast<int>(gears))
    if (const auto problem = model::envelope_problem(c)) out.push_back({problem->key, problem->message, {}});
}

void cold_limit_pairs(const Case& c, Out& out) {
  if (c.envelope.cold_below_k.has_value() != c.envelope.cold_time_limit_s.has_value())
    out.push_back({"envelope.cold_below_c", "envelope.cold_below_c and envelope.cold_time_limit_ms go together", {}});
}

void lining_complete(const Case& c, Out& out) {
  const model::Lining& l = c.lining;
  const bool any = l.wear_coefficient_m3_j || l.coating_thickness_m || l.reserve_new_m || l.reserve_min_m || l.surface_step_m || l.engagements_per_km ||
                   l.static_friction_rise_per_m || l.dynamic_friction_change_per_m || l.groove_flank_angle_rad || l.hot_body_heat_capacity_j_k || l.hot_body_conductance_w_k || l.hot_body_heat_share ||
                   l.max_temperature_k || l.hot_body_effusivity || l.burst_shifts || l.burst_interval_s;
  const bool all = l.wear_coefficient_m3_j && l.coating_thickness_m && l.reserve_new_m && l.reserve_min_m;
  const std::vector<std::string> set = {"lining.wear_coefficient_mm3_j", "lining.coating_thickness_mm", "lining.reserve_new_mm", "lining.reserve_min_mm"};
  if (any && !all) {
    out.push_back({"lining.wear_coefficient_mm3_j", "the lining's wear coefficient, coating thickness and wear reserve (new and least) go together: "
                                                    "a life needs each of them", {}, {set.begin() + 1, set.end()}});
    return;
  }
  if (!all) return;
  if (!(*l.reserve_min_m < *l.reserve_new_m))
    out.push_back({"lining.reserve_min_mm", "the least reserve (" + str(*l.reserve_min_m * 1e3) + " mm) must be below the new one (" +
                                                str(*l.reserve_new_m * 1e3) + " mm)", {}, {"lining.reserve_new_mm"}});
  const bool any_body = l.hot_body_heat_capacity_j_k || l.hot_body_conductance_w_k || l.hot_body_heat_share || l.max_temperature_k;
  const bool body = l.hot_body_heat_capacity_j_k && l.hot_body_conductance_w_k && l.hot_body_heat_share && l.max_temperature_k;
  if (any_body && !body)
    out.push_back({"lining.hot_body_heat_capacity_j_k", "the hot body's heat capacity, conductance, heat share and the lining's temperature limit go together: "
                                                        "its temperature needs each of them",
                   {}, {"lining.hot_body_conductance_w_k", "lining.hot_body_heat_share", "lining.max_temperature_c"}});
  if ((l.hot_body_effusivity || l.burst_shifts || l.burst_interval_s) && !body)
    out.push_back({l.hot_body_effusivity ? "lining.hot_body_effusivity_j_m2_k_s05" : "lining.burst_shifts",
                   "a flash or a burst needs the hot body (lining.hot_body_heat_capacity_j_k, _conductance_w_k, _heat_share, lining.max_temperature_c)", {}});
  if (l.burst_shifts.has_value() != l.burst_interval_s.has_value())
    out.push_back({"lining.burst_shifts", "lining.burst_shifts and lining.burst_interval_s go together", {}, {"lining.burst_interval_s"}});
  if (l.burst_shifts && *l.burst_shifts != std::round(*l.burst_shifts))
    out.push_back({"lining.burst_shifts", "must be a whole number of shifts (" + str(*l.burst_shifts) + ")", {}});
  // Both frictions are linear in the wear depth, which never passes the coating (M57): held at
  // both ends, the worn dynamic friction stays above 0 and at or below the worn static one.
  const double t = *l.coating_thickness_m;
  const double worn_dynamic = c.cone.friction_dynamic + l.dynamic_friction_change_per_m.value_or(0) * t;
  const double worn_static = c.cone.friction_static + l.static_friction_rise_per_m.value_or(0) * t;
  if (!(worn_dynamic > 0) || worn_dynamic > worn_static)
    out.push_back({"lining.dynamic_friction_change_per_mm", "takes the dynamic cone friction to " + str(worn_dynamic) + " at the coating's depth (" +
                                                                str(t * 1e3) + " mm): worn, it must stay above 0 and at or below the static friction (" +
                                                                str(worn_static) + ")",
                   {}, {"cone.friction_dynamic", "lining.coating_thickness_mm", "lining.static_friction_rise_per_mm"}});
  const double step = l.surface_step_m.value_or(0);
  if (step * (c.cone.count - 1) / 2 >= c.cone.mean_radius_m)
    out.push_back({"lining.surface_step_mm", "puts the innermost of " + std::to_string(c.cone.count) + " friction surfaces at or below the axis: " +
                                                 "(count - 1) / 2 steps must stay below the mean cone radius " + str(c.cone.mean_radius_m * 1e3) + " mm",
                   {}, {"cone.count", "cone.mean_diameter_mm"}});
}

void bounds_in_order(const Case& c, Out& out) {
  const model::DesignBounds& b = c.bounds;
  for (const model::DesignVariableInfo& v : model::design_variables())
    if (b.max(v.id) < b.min(v.id))
      out.push_back({std::string(v.max_key), "the upper bound is below the lower bound", {}, {std::string(v.min_key)}});
  if (b.radius_ratio_max < b.radius_ratio_min)
    out.push_back({"bounds.radius_ratio_max", "the upper bound is below the lower bound", {}, {"bounds.radius_ratio_min"}});
  auto pair = [&](const std::optional<double>& low, const std::optional<double>& high, const char* low_key, const char* high_key) {
    if (low.has_value() != high.has_value())
      out.push_back({low ? high_key : low_key, std::string("missing: ") + low_key + " and " + high_key + " go together (both: optimise --transmission varies it)", {}, {low ? low_key : high_key}});
    else if (low && !(*low < *high))
      out.push_back({high_key, "the upper bound is not above the lower bound", {}, {low_key}});
  };
  pair(b.supply_pressure_min_pa, b.supply_pressure_max_pa, "bounds.supply_pressure_min_bar", "bounds.supply_pressure_max_bar");
  pair(b.piston_diameter_min_m, b.piston_diameter_max_m, "bounds.piston_diameter_min_mm", "bounds.piston_diameter_max_mm");
}

void constant_drag_needs_slip(const Case& c, Out& out) {
  if (c.drag.model == model::DragModel::Constant && !c.operating.initial_slip_rad_s)
    out.push_back({"operating.initial_slip_rad_s",
                   "missing: required with drag.model = \"constant\" (no drag model to find the idle speed from)", "drag.model"});
}

void sleeve_force_matches_hydraulics(const Case& c, Out& out) {
  const double hydraulic_n = c.actuator.hydraulic_force_limit_n();
  if (c.actuator.max_sleeve_force_n && std::abs(*c.actuator.max_sleeve_force_n - hydraulic_n) > 0.05 * hydraulic_n)
    out.push_back({"actuator.max_sleeve_force_n", "given " + str(*c.actuator.max_sleeve_force_n) + " N, but supply pressure x piston area is " +
                                                      str(hydraulic_n) + " N; accepted within 5 % of it (or leave the key out to derive it)",
                   {}, {"actuator.supply_pressure_bar", "actuator.piston_diameter_mm"}});
}

} // namespace

const std::vector<Relation>& case_relations() {
  static const std::vector<Relation> table = {
      {"cone.friction_static >= cone.friction_dynamic", friction_order},
      {"oil.viscosity_100c_mm2_s < oil.viscosity_40c_mm2_s", viscosity_order},
      {"operating.previous_gear != gear.number", previous_gear_differs},
      {"chamfer.tip_land_half_width_mm < chamfer.gear_overlap_mm", tip_land_within_overlap},
      {"chamfer.gear_overlap_mm < pi chamfer.pitch_diameter_mm / (2 chamfer.teeth)", overlap_within_half_pitch},
      {"every per-gear list of transmission has one entry per transmission.gear_ratios", one_entry_per_gear},
      {"gear.number, operating.previous_gear <= the transmission's gears", gears_exist},
      {"operating.previous_gear on the other input shaft (transmission.gear_shaft)", previous_gear_on_other_shaft},
      {"the package leaves the sleeve radial room across from the input shaft", package_has_room},
      {"outer radii above inner (shafts, clutch1, clutch2); transmission.max_engine_speed_rpm > idle", outer_above_inner},
      {"oil.cold_point_c and oil.viscosity_cold_mm2_s together", cold_point_pairs},
      {"envelope weights: one per value, at least one positive", envelope_weights},
      {"envelope.engine_speeds_rpm and envelope.oil_temps_c together", envelope_complete},
      {"the envelope's weights leave a point of positive weight (model/envelope_weights)", envelope_weighs_something},
      {"envelope.cold_below_c and envelope.cold_time_limit_ms together", cold_limit_pairs},
      {"each design variable's bounds, bounds.radius_ratio and the actuator's bounds in order (lower <= upper), the actuator's in pairs", bounds_in_order},
      {"drag.model = \"constant\" needs operating.initial_slip_rad_s", constant_drag_needs_slip},
      {"lining: wear coefficient, coating thickness and both reserves together, the least reserve below the new, every surface above the axis, the hot body whole, a burst whole and in whole shifts", lining_complete},
      {"actuator.max_sleeve_force_n within 5 % of supply pressure x piston area", sleeve_force_matches_hydraulics},
  };
  return table;
}

std::vector<Violation> violations_of(const model::Case& c) {
  std::vector<Violation> out;
  for (const Relation& r : case_relations()) r.check(c, out);
  return out;
}

std::vector<Violation> implausible_values(const model::Case& c) {
  std::vector<Violation> out;
  for (const model::DesignVariableInfo& v : model::design_variables()) {
    const double value = model::value_si(c, v.id) / v.si_per_unit;
    const double lo = c.bounds.min(v.id) / v.si_per_unit, hi = c.bounds.max(v.id) / v.si_per_unit;
    if (!(lo > 0) || !(hi >= lo) || (value >= lo / 10 && value <= 10 * hi)) continue;
    const std::string unit = v.unit.empty() ? "" : " " + std::string(v.unit);
    std::string message = "value " + str(value) + unit + " is far outside its bounds [" + str(lo) + ", " + str(hi) + "]" + unit + " (" +
                          std::string(v.min_key) + ", " + std::string(v.max_key) + ")";
    struct Slip {
      double factor;
      const char* words;
    };
    const std::vector<Slip> slips = v.unit == "mm" ? std::vector<Slip>{{1e3, "metres typed as mm"}, {1e-3, "micrometres typed as mm"}}
                                    : v.unit == "deg" ? std::vector<Slip>{{180 / model::kPi, "radians typed as degrees"}}
                                                      : std::vector<Slip>{};
    for (const Slip& s : slips)
      if (value * s.factor >= lo && value * s.factor <= hi)
        message += "; " + std::string(s.words) + "? " + str(value * s.factor) + unit + " would be inside";
    out.push_back({std::string(v.case_key), message + "; accepted, but check the unit", {}, {}});
  }
  return out;
}

} // namespace syncopt::cases
