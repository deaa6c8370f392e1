#include "syncopt/cases/case_schema.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

namespace syncopt::cases {
namespace {

using model::Case;
constexpr double kMm = 1e-3;
constexpr double kRpm = model::kRadSPerRpm;
constexpr bool kOpen = true;
constexpr bool kClosed = false;

// Helpers so each row of the table below reads as one line.
KeySpec num(std::string_view path, std::string_view unit, double min, bool min_open, double max, bool max_open,
            double scale, double& (*field)(Case&), std::string_view meaning) {
  KeySpec k;
  k.path = path;
  k.unit = unit;
  k.min = min;
  k.min_open = min_open;
  k.max = max;
  k.max_open = max_open;
  k.scale = scale;
  k.number = field;
  k.meaning = meaning;
  return k;
}
// A number that may be absent: the field is a std::optional, empty when not given.
KeySpec num(std::string_view path, std::string_view unit, double min, bool min_open, double max, bool max_open,
            double scale, std::optional<double>& (*field)(Case&), std::string_view meaning) {
  KeySpec k = num(path, unit, min, min_open, max, max_open, scale, static_cast<double& (*)(Case&)>(nullptr), meaning);
  k.optional_number = field;
  return k;
}
// A design variable's value and its two bounds: key, unit, range and SI scale from its row of
// the design-variable table.
KeySpec design_value(model::DesignVariable id) {
  const model::DesignVariableInfo& v = model::info_of(id);
  return num(v.case_key, v.unit, v.range_min, v.range_min_open, v.range_max, kClosed, v.si_per_unit, v.si, v.meaning);
}
template <std::size_t I, bool Upper>
double& bound_field(Case& c) {
  return Upper ? c.bounds.max_si[I] : c.bounds.min_si[I];
}
template <std::size_t... I>
constexpr std::array<double& (*)(Case&), 2 * sizeof...(I)> bound_fields(std::index_sequence<I...>) {
  return {bound_field<I, false>..., bound_field<I, true>...};
}
KeySpec design_bound(const model::DesignVariableInfo& v, bool upper) {
  static constexpr auto fields = bound_fields(std::make_index_sequence<model::kDesignVariableCount>{});
  static std::array<std::string, 2 * model::kDesignVariableCount> meanings; // the schema is built once
  const std::size_t at = (upper ? model::kDesignVariableCount : 0) + model::index_of(v.id);
  meanings[at] = std::string(upper ? "upper" : "lower") + " bound of the " + std::string(v.quantity);
  return num(upper ? v.max_key : v.min_key, v.unit, v.range_min, v.range_min_open, v.range_max, kClosed, v.si_per_unit,
             fields[at], meanings[at]);
}
KeySpec optional(KeySpec k, double default_value = model::kNotGiven) {
  k.required = false;
  k.default_value = default_value;
  return k;
}
KeySpec integer(std::string_view path, int min, int max, int& (*field)(Case&), std::string_view meaning) {
  KeySpec k;
  k.path = path;
  k.kind = ValueKind::Integer;
  k.min = min;
  k.max = max;
  k.integer = field;
  k.meaning = meaning;
  return k;
}
KeySpec text(std::string_view path, std::vector<std::string_view> choices, std::string& (*field)(Case&),
             std::string_view meaning) {
  KeySpec k;
  k.path = path;
  k.kind = ValueKind::Text;
  k.choices = std::move(choices);
  k.text = field;
  k.meaning = meaning;
  return k;
}

// A choice among an enum's file names (its enum_names), stored as the enum.
template <class E>
KeySpec choice(std::string_view path, E& (*field)(Case&), std::string_view meaning) {
  KeySpec k;
  k.path = path;
  k.kind = ValueKind::Text;
  const auto names = enum_names(E{}); // views of literals: they outlive the array
  k.choices.assign(names.begin(), names.end());
  k.choice_get = [field](Case& c) { return static_cast<std::size_t>(field(c)); };
  k.choice_set = [field](Case& c, std::size_t i) { field(c) = static_cast<E>(i); };
  k.meaning = meaning;
  return k;
}

KeySpec flag(std::string_view path, bool& (*field)(Case&), std::string_view meaning) {
  KeySpec k;
  k.path = path;
  k.kind = ValueKind::Boolean;
  k.flag = field;
  k.required = false; // switches default to on
  k.meaning = meaning;
  return k;
}
KeySpec list(std::string_view path, std::string_view unit, double min, bool min_open, double max, double scale,
             std::vector<double>& (*field)(Case&), std::string_view meaning) {
  KeySpec k;
  k.path = path;
  k.kind = ValueKind::NumberList;
  k.unit = unit;
  k.min = min;
  k.min_open = min_open;
  k.max = max;
  k.scale = scale;
  k.numbers = field;
  k.meaning = meaning;
  return k;
}

std::vector<KeySpec> make_schema() {
  std::vector<KeySpec> s;
  // clang-format off
  s.push_back(text("case.name", {}, [](Case& c) -> std::string& { return c.name; }, "name of the case"));
  s.back().required = false;

  s.push_back(num("actuator.supply_pressure_bar", "bar", 0, kOpen, 200, kClosed, 1e5, [](Case& c) -> double& { return c.actuator.supply_pressure_pa; }, "supply pressure P_IN (gauge)"));
  s.push_back(num("actuator.piston_diameter_mm", "mm", 0, kOpen, 200, kClosed, kMm, [](Case& c) -> double& { return c.actuator.piston_diameter_m; }, "piston diameter D_S"));
  s.push_back(num("actuator.solenoid_delay_ms", "ms", 0, kClosed, 1000, kClosed, 1e-3, [](Case& c) -> double& { return c.actuator.solenoid_delay_s; }, "solenoid time constant tau"));
  s.push_back(num("actuator.apply_orifice_diameter_mm", "mm", 0, kOpen, 20, kClosed, kMm, [](Case& c) -> double& { return c.actuator.apply_orifice_diameter_m; }, "apply-chamber orifice D_CV1"));
  s.push_back(num("actuator.vent_orifice_diameter_mm", "mm", 0, kOpen, 20, kClosed, kMm, [](Case& c) -> double& { return c.actuator.vent_orifice_diameter_m; }, "vented-chamber orifice D_CV2"));
  s.push_back(num("actuator.discharge_coefficient", "", 0, kOpen, 1, kClosed, 1, [](Case& c) -> double& { return c.actuator.discharge_coefficient; }, "orifice discharge coefficient C_D"));
  s.push_back(num("actuator.leakage_gap_um", "um", 0, kClosed, 100, kClosed, 1e-6, [](Case& c) -> double& { return c.actuator.leakage_gap_m; }, "piston leakage gap c_RS"));
  s.push_back(num("actuator.bulk_modulus_gpa", "GPa", 0, kOpen, 3, kClosed, 1e9, [](Case& c) -> double& { return c.actuator.bulk_modulus_pa; }, "effective bulk modulus B"));
  s.push_back(num("actuator.dead_volume_cm3", "cm3", 0, kOpen, 1000, kClosed, 1e-6, [](Case& c) -> double& { return c.actuator.dead_volume_m3; }, "dead volume V0 per chamber"));
  s.push_back(optional(num("actuator.max_sleeve_force_n", "N", 0, kOpen, 1e5, kClosed, 1, [](Case& c) -> std::optional<double>& { return c.actuator.max_sleeve_force_n; }, "maximum sleeve force F_A; derived as P_IN A_S when absent")));

  s.push_back(num("sleeve.mass_kg", "kg", 0, kOpen, 100, kClosed, 1, [](Case& c) -> double& { return c.sleeve.mass_kg; }, "sleeve + fork + rod + piston mass m_S"));
  s.push_back(num("sleeve.cone_contact_travel_mm", "mm", 0, kOpen, 50, kClosed, kMm, [](Case& c) -> double& { return c.sleeve.cone_contact_travel_m; }, "travel to cone contact x_c"));
  s.push_back(num("sleeve.second_free_travel_mm", "mm", 0, kClosed, 50, kClosed, kMm, [](Case& c) -> double& { return c.sleeve.second_free_travel_m; }, "travel over the ring teeth, unblocked to gear chamfer"));
  s.push_back(num("sleeve.final_travel_mm", "mm", 0, kClosed, 50, kClosed, kMm, [](Case& c) -> double& { return c.sleeve.final_travel_m; }, "travel from chamfer cleared to end stop L_final"));

  s.push_back(num("ring.mass_kg", "kg", 0, kOpen, 10, kClosed, 1, [](Case& c) -> double& { return c.ring.mass_kg; }, "blocker ring mass m_R"));
  s.push_back(num("ring.inertia_kgm2", "kg m^2", 0, kOpen, 1, kClosed, 1, [](Case& c) -> double& { return c.ring.inertia_kgm2; }, "blocker ring inertia I_R"));
  s.push_back(num("ring.spline_friction", "", 0, kClosed, 1, kOpen, 1, [](Case& c) -> double& { return c.ring.spline_friction; }, "sleeve-spline friction on the ring teeth mu_R"));

  s.push_back(design_value(model::DesignVariable::ConeAngle));
  s.push_back(design_value(model::DesignVariable::ConeRadius));
  s.push_back(num("cone.land_semi_width_mm", "mm", 0, kOpen, 50, kClosed, kMm, [](Case& c) -> double& { return c.cone.land_semi_width_m; }, "semi-width b of one land of the grooved cone"));
  s.push_back(integer("cone.land_count", 1, 100, [](Case& c) -> int& { return c.cone.land_count; }, "number of lands n_L"));
  s.push_back(num("cone.residual_film_um", "um", 0, kOpen, 1000, kClosed, 1e-6, [](Case& c) -> double& { return c.cone.residual_film_m; }, "residual film h_0 at contact"));
  s.push_back(num("cone.face_width_mm", "mm", 0, kOpen, 200, kClosed, kMm, [](Case& c) -> double& { return c.cone.face_width_m; }, "friction face width w_cone"));
  s.push_back(num("cone.friction_dynamic", "", 0, kOpen, 1, kOpen, 1, [](Case& c) -> double& { return c.cone.friction_dynamic; }, "dynamic cone friction mu_C"));
  s.push_back(num("cone.friction_static", "", 0, kOpen, 1, kOpen, 1, [](Case& c) -> double& { return c.cone.friction_static; }, "static cone friction mu_C,S (>= mu_C)"));
  s.push_back(integer("cone.count", 1, 3, [](Case& c) -> int& { return c.cone.count; }, "friction surfaces n_c (single, double, triple cone)"));

  s.push_back(design_value(model::DesignVariable::ChamferAngle));
  s.push_back(design_value(model::DesignVariable::ChamferRadius));
  s.push_back(num("chamfer.friction", "", 0, kClosed, 1, kOpen, 1, [](Case& c) -> double& { return c.chamfer.friction; }, "chamfer friction mu_I"));
  s.push_back(num("chamfer.blocking_overlap_mm", "mm", 0, kOpen, 50, kClosed, kMm, [](Case& c) -> double& { return c.chamfer.blocking_overlap_m; }, "ring chamfer overlap d_B at R_I"));
  s.push_back(num("chamfer.gear_overlap_mm", "mm", 0, kOpen, 50, kClosed, kMm, [](Case& c) -> double& { return c.chamfer.gear_overlap_m; }, "largest circumferential gear-chamfer overlap w_gc"));
  s.push_back(num("chamfer.tip_land_half_width_mm", "mm", 0, kClosed, 50, kClosed, kMm, [](Case& c) -> double& { return c.chamfer.tip_land_half_width_m; }, "half-width e_tip of the tooth tip land"));
  s.push_back(integer("chamfer.teeth", 3, 500, [](Case& c) -> int& { return c.chamfer.teeth; }, "number of sleeve / gear dog teeth z"));

  s.push_back(integer("gear.number", 1, 10, [](Case& c) -> int& { return c.gear.number; }, "gear being engaged"));
  s.push_back(optional(num("gear.reflected_inertia_kgm2", "kg m^2", 0, kOpen, 100, kClosed, 1, [](Case& c) -> std::optional<double>& { return c.gear.reflected_inertia_kgm2; }, "reflected inertia I_FW of the free gear; from the transmission when absent")));

  s.push_back(num("detent.force_n", "N", 0, kClosed, 1e4, kClosed, 1, [](Case& c) -> double& { return c.detent.force_n; }, "detent force F_d0 at neutral"));
  s.push_back(num("detent.travel_mm", "mm", 0, kOpen, 50, kClosed, kMm, [](Case& c) -> double& { return c.detent.travel_m; }, "travel x_d over which the detent force falls to zero"));

  s.push_back(num("losses.coulomb_force_n", "N", 0, kClosed, 1e4, kClosed, 1, [](Case& c) -> double& { return c.losses.coulomb_force_n; }, "Coulomb friction F_c of fork and seals"));
  s.push_back(num("losses.viscous_ns_per_m", "N s/m", 0, kClosed, 1e5, kClosed, 1, [](Case& c) -> double& { return c.losses.viscous_coefficient_ns_m; }, "viscous loss coefficient c_v"));

  s.push_back(num("oil.temperature_c", "degC", -50, kClosed, 150, kClosed, 1, [](Case& c) -> double& { return c.oil.temperature_k; }, "sump oil temperature"));
  s.back().offset = 273.15; // degC to K
  s.push_back(num("oil.viscosity_40c_mm2_s", "mm^2/s", 2, kClosed, 1e4, kClosed, 1e-6, [](Case& c) -> double& { return c.oil.kinematic_viscosity_40c_m2_s; }, "kinematic viscosity at 40 degC"));
  s.push_back(num("oil.viscosity_100c_mm2_s", "mm^2/s", 2, kClosed, 1e4, kClosed, 1e-6, [](Case& c) -> double& { return c.oil.kinematic_viscosity_100c_m2_s; }, "kinematic viscosity at 100 degC"));
  s.push_back(num("oil.density_15c_kg_m3", "kg/m^3", 500, kClosed, 1500, kClosed, 1, [](Case& c) -> double& { return c.oil.density_15c_kg_m3; }, "density at 15 degC"));
  s.push_back(num("oil.density_coefficient_per_k", "1/K", 0, kClosed, 2e-3, kClosed, 1, [](Case& c) -> double& { return c.oil.density_coefficient_per_k; }, "thermal expansion a_rho of the density"));
  s.push_back(optional(num("oil.cold_point_c", "degC", -60, kClosed, 30, kClosed, 1, [](Case& c) -> std::optional<double>& { return c.oil.cold_point_k; }, "third viscosity point for a Vogel fit (with oil.viscosity_cold_mm2_s)")));
  s.back().offset = 273.15;
  s.push_back(optional(num("oil.viscosity_cold_mm2_s", "mm^2/s", 2, kClosed, 1e6, kClosed, 1e-6, [](Case& c) -> std::optional<double>& { return c.oil.kinematic_viscosity_cold_m2_s; }, "kinematic viscosity at oil.cold_point_c")));
  s.push_back(num("oil.heat_capacity_j_kgk", "J/(kg K)", 500, kClosed, 5000, kClosed, 1, [](Case& c) -> double& { return c.oil.heat_capacity_j_kgk; }, "specific heat c_p"));
  s.push_back(num("oil.conductivity_w_mk", "W/(m K)", 0.01, kClosed, 1, kClosed, 1, [](Case& c) -> double& { return c.oil.conductivity_w_mk; }, "thermal conductivity k"));
  s.push_back(num("oil.surface_tension_n_m", "N/m", 0, kClosed, 0.1, kClosed, 1, [](Case& c) -> double& { return c.oil.surface_tension_n_m; }, "surface tension sigma"));
  s.push_back(num("oil.contact_angle_cos", "", -1, kClosed, 1, kClosed, 1, [](Case& c) -> double& { return c.oil.contact_angle_cos; }, "cosine of the meniscus contact angle"));

  s.push_back(integer("operating.previous_gear", 1, 10, [](Case& c) -> int& { return c.operating.previous_gear; }, "active gear during preselection (shift from)"));
  s.push_back(num("operating.engine_speed_rpm", "rpm", 0, kOpen, 20000, kClosed, kRpm, [](Case& c) -> double& { return c.operating.engine_speed_rad_s; }, "engine speed w_e"));
  s.push_back(optional(num("operating.initial_slip_rad_s", "rad/s", -5000, kClosed, 5000, kClosed, 1, [](Case& c) -> std::optional<double>& { return c.operating.initial_slip_rad_s; }, "gear slip w_G - w_o at t = 0; idle equilibrium when absent")));
  s.push_back(optional(num("operating.alignment_rad", "rad", -6.3, kClosed, 6.3, kClosed, 1, [](Case& c) -> std::optional<double>& { return c.operating.alignment_rad; }, "tooth alignment psi_0 at the start of indexing; ideal gap when absent")));

  s.push_back(choice("drag.model", +[](Case& c) -> model::DragModel& { return c.drag.model; }, "drag torque model: drag.md's components, or a constant"));
  s.back().required = false;
  s.push_back(optional(num("drag.constant_nm", "N m", 0, kClosed, 1e4, kClosed, 1, [](Case& c) -> double& { return c.drag.constant_torque_nm; }, "constant drag opposing synchronisation"), 2.0));

  s.push_back(flag("drag.clutch", [](Case& c) -> bool& { return c.drag.components.clutch; }, "open wet clutch drag on (default true)"));
  s.push_back(flag("drag.couette", [](Case& c) -> bool& { return c.drag.components.couette; }, "Couette flow between the input shafts on"));
  s.push_back(flag("drag.bearings", [](Case& c) -> bool& { return c.drag.components.bearings; }, "bearing drag on"));
  s.push_back(flag("drag.churning", [](Case& c) -> bool& { return c.drag.components.churning; }, "gear churning on"));
  s.push_back(flag("drag.windage", [](Case& c) -> bool& { return c.drag.components.windage; }, "gear windage on"));

  s.push_back(list("transmission.gear_ratios", "", 0.2, kClosed, 10, 1, [](Case& c) -> std::vector<double>& { return c.transmission.gear_ratios; }, "gear-pair ratio of each gear, input / output speed"));
  s.push_back(list("transmission.final_drives", "", 1, kClosed, 10, 1, [](Case& c) -> std::vector<double>& { return c.transmission.final_drives; }, "final drive of the output shaft carrying each gear"));
  s.push_back(list("transmission.gear_shaft", "", 1, kClosed, 2, 1, [](Case& c) -> std::vector<double>& { return c.transmission.gear_shaft; }, "input shaft of each gear: 1 inner (clutch 1), 2 outer (clutch 2)"));
  s.back().integral = true;
  s.push_back(list("transmission.idler_inertia_kgm2", "kg m^2", 0, kOpen, 1, 1, [](Case& c) -> std::vector<double>& { return c.transmission.idler_inertia_kgm2; }, "inertia of each idler gear"));
  s.push_back(list("transmission.idler_pitch_radius_mm", "mm", 0, kOpen, 500, kMm, [](Case& c) -> std::vector<double>& { return c.transmission.idler_pitch_radius_m; }, "pitch radius of each idler gear"));
  s.push_back(list("transmission.idler_dipped", "", 0, kClosed, 1, 1, [](Case& c) -> std::vector<double>& { return c.transmission.idler_dipped; }, "1 where the idler dips into the sump"));
  s.back().integral = true;
  s.push_back(num("transmission.pinion_inertia_kgm2", "kg m^2", 0, kClosed, 1, kClosed, 1, [](Case& c) -> double& { return c.transmission.pinion_inertia_kgm2; }, "inertia of each fixed pinion"));
  s.push_back(num("transmission.inner_shaft_inertia_kgm2", "kg m^2", 0, kClosed, 1, kClosed, 1, [](Case& c) -> double& { return c.transmission.inner_shaft_inertia_kgm2; }, "inner input shaft IS1"));
  s.push_back(num("transmission.outer_shaft_inertia_kgm2", "kg m^2", 0, kClosed, 1, kClosed, 1, [](Case& c) -> double& { return c.transmission.outer_shaft_inertia_kgm2; }, "outer (hollow) input shaft IS2"));
  s.push_back(num("transmission.idle_engine_speed_rpm", "rpm", 0, kOpen, 20000, kClosed, kRpm, [](Case& c) -> double& { return c.transmission.idle_engine_speed_rad_s; }, "lowest engine speed of the drag maps"));
  s.push_back(num("transmission.max_engine_speed_rpm", "rpm", 0, kOpen, 20000, kClosed, kRpm, [](Case& c) -> double& { return c.transmission.max_engine_speed_rad_s; }, "highest engine speed of the drag maps"));

  // clutch1: outer clutch K1 (drives the inner shaft)
  s.push_back(num("clutch1.inner_radius_mm", "mm", 0, kOpen, 500, kClosed, kMm, [](Case& c) -> double& { return c.transmission.clutch1.inner_radius_m; }, "inner radius r_i of the lining"));
  s.push_back(num("clutch1.outer_radius_mm", "mm", 0, kOpen, 500, kClosed, kMm, [](Case& c) -> double& { return c.transmission.clutch1.outer_radius_m; }, "outer radius r_o of the lining"));
  s.push_back(integer("clutch1.interfaces", 1, 40, [](Case& c) -> int& { return c.transmission.clutch1.interfaces; }, "friction interfaces N_int"));
  s.push_back(num("clutch1.clearance_mm", "mm", 0, kOpen, 5, kClosed, kMm, [](Case& c) -> double& { return c.transmission.clutch1.clearance_m; }, "clearance h per interface"));
  s.push_back(num("clutch1.open_flow_l_min", "L/min", 0, kClosed, 100, kClosed, 1e-3 / 60, [](Case& c) -> double& { return c.transmission.clutch1.open_flow_m3_s; }, "cooling flow to the open pack"));
  s.push_back(num("clutch1.groove_factor", "", 0, kOpen, 1, kClosed, 1, [](Case& c) -> double& { return c.transmission.clutch1.groove_factor; }, "land-area factor k_g of grooved plates"));
  s.push_back(num("clutch1.mist_ratio", "", 0, kClosed, 1, kClosed, 1, [](Case& c) -> double& { return c.transmission.clutch1.mist_ratio; }, "mist viscosity ratio m of the aerated zone"));
  s.push_back(choice("clutch1.film_model", +[](Case& c) -> model::FilmModel& { return c.transmission.clutch1.film_model; }, "film closure: smooth area fraction, or Yuan's flow-limited radius"));
  s.back().required = false;
  s.push_back(flag("clutch1.film_heating", [](Case& c) -> bool& { return c.transmission.clutch1.film_heating; }, "lumped shear heating of the film"));
  s.push_back(num("clutch1.hub_inertia_kgm2", "kg m^2", 0, kClosed, 1, kClosed, 1, [](Case& c) -> double& { return c.transmission.clutch1.hub_inertia_kgm2; }, "hub and plates turning with the input shaft"));
  // clutch2: inner clutch K2 (drives the outer shaft)
  s.push_back(num("clutch2.inner_radius_mm", "mm", 0, kOpen, 500, kClosed, kMm, [](Case& c) -> double& { return c.transmission.clutch2.inner_radius_m; }, "inner radius r_i of the lining"));
  s.push_back(num("clutch2.outer_radius_mm", "mm", 0, kOpen, 500, kClosed, kMm, [](Case& c) -> double& { return c.transmission.clutch2.outer_radius_m; }, "outer radius r_o of the lining"));
  s.push_back(integer("clutch2.interfaces", 1, 40, [](Case& c) -> int& { return c.transmission.clutch2.interfaces; }, "friction interfaces N_int"));
  s.push_back(num("clutch2.clearance_mm", "mm", 0, kOpen, 5, kClosed, kMm, [](Case& c) -> double& { return c.transmission.clutch2.clearance_m; }, "clearance h per interface"));
  s.push_back(num("clutch2.open_flow_l_min", "L/min", 0, kClosed, 100, kClosed, 1e-3 / 60, [](Case& c) -> double& { return c.transmission.clutch2.open_flow_m3_s; }, "cooling flow to the open pack"));
  s.push_back(num("clutch2.groove_factor", "", 0, kOpen, 1, kClosed, 1, [](Case& c) -> double& { return c.transmission.clutch2.groove_factor; }, "land-area factor k_g of grooved plates"));
  s.push_back(num("clutch2.mist_ratio", "", 0, kClosed, 1, kClosed, 1, [](Case& c) -> double& { return c.transmission.clutch2.mist_ratio; }, "mist viscosity ratio m of the aerated zone"));
  s.push_back(choice("clutch2.film_model", +[](Case& c) -> model::FilmModel& { return c.transmission.clutch2.film_model; }, "film closure: smooth area fraction, or Yuan's flow-limited radius"));
  s.back().required = false;
  s.push_back(flag("clutch2.film_heating", [](Case& c) -> bool& { return c.transmission.clutch2.film_heating; }, "lumped shear heating of the film"));
  s.push_back(num("clutch2.hub_inertia_kgm2", "kg m^2", 0, kClosed, 1, kClosed, 1, [](Case& c) -> double& { return c.transmission.clutch2.hub_inertia_kgm2; }, "hub and plates turning with the input shaft"));
  s.push_back(num("shafts.couette_inner_radius_mm", "mm", 0, kOpen, 200, kClosed, kMm, [](Case& c) -> double& { return c.transmission.couette_inner_radius_m; }, "R1, outside radius of the inner shaft"));
  s.push_back(num("shafts.couette_outer_radius_mm", "mm", 0, kOpen, 200, kClosed, kMm, [](Case& c) -> double& { return c.transmission.couette_outer_radius_m; }, "R2, bore radius of the hollow shaft"));
  s.push_back(num("shafts.couette_length_mm", "mm", 0, kClosed, 2000, kClosed, kMm, [](Case& c) -> double& { return c.transmission.couette_length_m; }, "oil-filled length between the shafts"));

  s.push_back(num("bearings.support_f0", "", 0, kClosed, 50, kClosed, 1, [](Case& c) -> double& { return c.transmission.support_f0; }, "Palmgren f0 of the ball supports"));
  s.push_back(list("bearings.inner_shaft_support_dm_mm", "mm", 0, kOpen, 500, kMm, [](Case& c) -> std::vector<double>& { return c.transmission.inner_shaft_support_dm_m; }, "pitch diameters of the inner shaft's supports"));
  s.push_back(list("bearings.outer_shaft_support_dm_mm", "mm", 0, kOpen, 500, kMm, [](Case& c) -> std::vector<double>& { return c.transmission.outer_shaft_support_dm_m; }, "pitch diameters of the outer shaft's supports"));
  s.push_back(num("bearings.needle_f0", "", 0, kClosed, 50, kClosed, 1, [](Case& c) -> double& { return c.transmission.needle_f0; }, "Palmgren f0 of the needle bearings"));
  s.push_back(list("bearings.intershaft_needle_dm_mm", "mm", 0, kOpen, 500, kMm, [](Case& c) -> std::vector<double>& { return c.transmission.intershaft_needle_dm_m; }, "needle bearings between the input shafts"));
  s.push_back(num("bearings.idler_needle_dm_mm", "mm", 0, kOpen, 500, kClosed, kMm, [](Case& c) -> double& { return c.transmission.idler_needle_dm_m; }, "each idler's needle bearing"));

  s.push_back(num("churning.immersion_mm", "mm", 0, kClosed, 200, kClosed, kMm, [](Case& c) -> double& { return c.transmission.churning_immersion_m; }, "immersion depth h of a dipped idler"));
  s.push_back(num("churning.face_width_mm", "mm", 0, kOpen, 200, kClosed, kMm, [](Case& c) -> double& { return c.transmission.churning_face_width_m; }, "face width b of the dipped idlers"));
  s.push_back(num("churning.sump_volume_l", "L", 0, kOpen, 100, kClosed, 1e-3, [](Case& c) -> double& { return c.transmission.sump_volume_m3; }, "sump oil volume V0"));

  s.push_back(num("windage.multiplier", "", 0, kClosed, 10, kClosed, 1, [](Case& c) -> double& { return c.transmission.windage_multiplier; }, "teeth and periphery over the free disk"));
  s.push_back(num("windage.gas_density_kg_m3", "kg/m^3", 0, kClosed, 100, kClosed, 1, [](Case& c) -> double& { return c.transmission.windage_gas_density_kg_m3; }, "air or oil-mist density"));
  s.push_back(num("windage.gas_viscosity_mm2_s", "mm^2/s", 0, kOpen, 1000, kClosed, 1e-6, [](Case& c) -> double& { return c.transmission.windage_gas_viscosity_m2_s; }, "air or oil-mist kinematic viscosity"));

  s.push_back(num("constraints.lock_margin", "", 0, kClosed, 0.5, kClosed, 1, [](Case& c) -> double& { return c.requirements.lock_margin; }, "cone_lock design margin: mu_C,S / sin(alpha) <= 1 - margin"));
  s.push_back(num("constraints.blocking_margin", "", 0, kClosed, 0.5, kClosed, 1, [](Case& c) -> double& { return c.requirements.blocking_margin; }, "blocking design margin: T_B / T_C <= 1 - margin"));
  s.push_back(num("constraints.sync_margin", "", 0, kClosed, 0.9, kClosed, 1, [](Case& c) -> double& { return c.requirements.sync_margin; }, "sync_capacity design margin"));
  s.push_back(num("constraints.block_out_margin", "", 0, kClosed, 0.9, kClosed, 1, [](Case& c) -> double& { return c.requirements.block_out_margin; }, "block_out design margin"));
  s.push_back(num("constraints.indexing_margin", "", 0, kClosed, 0.9, kClosed, 1, [](Case& c) -> double& { return c.requirements.indexing_margin; }, "indexing design margin"));
  s.push_back(num("constraints.friction_scatter", "", 0, kClosed, 0.5, kClosed, 1, [](Case& c) -> double& { return c.requirements.friction_scatter; }, "friction coefficients vary by +- this fraction"));
  s.push_back(num("constraints.max_specific_work_j_mm2", "J/mm^2", 0, kOpen, 10, kClosed, 1e6, [](Case& c) -> double& { return c.requirements.max_specific_work_j_m2; }, "ring material: friction work per surface"));
  s.push_back(num("constraints.max_specific_power_w_mm2", "W/mm^2", 0, kOpen, 100, kClosed, 1e6, [](Case& c) -> double& { return c.requirements.max_specific_power_w_m2; }, "ring material: mean friction power per surface"));
  s.push_back(num("constraints.max_cone_pressure_n_mm2", "N/mm^2", 0, kOpen, 100, kClosed, 1e6, [](Case& c) -> double& { return c.requirements.max_cone_pressure_pa; }, "lining: allowed contact pressure of the cone at the full sleeve force"));
  s.push_back(optional(num("constraints.severe_engine_speed_rpm", "rpm", 0, kOpen, 20000, kClosed, kRpm, [](Case& c) -> std::optional<double>& { return c.requirements.severe_engine_speed_rad_s; }, "a kick-down: the design shift at this engine speed, for the thermal check")));
  s.push_back(list("constraints.oil_temps_c", "degC", -50, kClosed, 150, 1, [](Case& c) -> std::vector<double>& { return c.requirements.oil_temperatures_k; }, "oil temperatures of the drag map"));
  s.back().offset = 273.15;
  s.push_back(integer("constraints.map_speeds", 2, 1000, [](Case& c) -> int& { return c.requirements.map_speeds; }, "engine speeds of the drag map, idle to maximum"));
  s.push_back(optional(integer("constraints.check_alignments", 1, 64, [](Case& c) -> int& { return c.requirements.check_alignments; }, "tooth alignments over one pitch at which check simulates the design shift (besides tip on tip and the flank extremes)"), 8));
  s.push_back(optional(integer("constraints.alignment_scan", 16, 4096, [](Case& c) -> int& { return c.requirements.alignment_scan; }, "tooth alignments over one pitch at which check locates the failing bands (resolution: pitch / scan)"), 240));
  s.push_back(optional(num("constraints.max_failing_alignments_pct", "%", 0, kClosed, 100, kOpen, 0.01, [](Case& c) -> double& { return c.requirements.max_failing_alignment_fraction; }, "share of the pitch's alignments at which a shift may fail (a tip stall the shift control retries)"), 1.0));

  for (const model::DesignVariableInfo& v : model::design_variables()) {
    s.push_back(design_bound(v, false));
    s.push_back(design_bound(v, true));
  }
  s.push_back(num("bounds.radius_ratio_min", "", 0.5, kClosed, 3, kClosed, 1, [](Case& c) -> double& { return c.bounds.radius_ratio_min; }, "lower bound of R_I / R_C (paper: 1.1)"));
  s.push_back(num("bounds.radius_ratio_max", "", 0.5, kClosed, 3, kClosed, 1, [](Case& c) -> double& { return c.bounds.radius_ratio_max; }, "upper bound of R_I / R_C (paper: 1.3)"));
  s.push_back(num("bounds.max_sleeve_travel_mm", "mm", 0, kOpen, 100, kClosed, kMm, [](Case& c) -> double& { return c.bounds.max_sleeve_travel_m; }, "sleeve travel the package allows"));
  s.push_back(optional(num("bounds.supply_pressure_min_bar", "bar", 0, kOpen, 200, kClosed, 1e5, [](Case& c) -> std::optional<double>& { return c.bounds.supply_pressure_min_pa; }, "lower bound of a half's supply pressure in optimise --transmission; absent: fixed")));
  s.push_back(optional(num("bounds.supply_pressure_max_bar", "bar", 0, kOpen, 200, kClosed, 1e5, [](Case& c) -> std::optional<double>& { return c.bounds.supply_pressure_max_pa; }, "upper bound of a half's supply pressure in optimise --transmission (the valve's)")));
  s.push_back(optional(num("bounds.piston_diameter_min_mm", "mm", 0, kOpen, 200, kClosed, kMm, [](Case& c) -> std::optional<double>& { return c.bounds.piston_diameter_min_m; }, "lower bound of a synchroniser's piston diameter in optimise --transmission; absent: fixed")));
  s.push_back(optional(num("bounds.piston_diameter_max_mm", "mm", 0, kOpen, 200, kClosed, kMm, [](Case& c) -> std::optional<double>& { return c.bounds.piston_diameter_max_m; }, "upper bound of a synchroniser's piston diameter in optimise --transmission (the package's)")));

  s.push_back(list("package.input_shaft_radius_mm", "mm", 0, kOpen, 200, kMm, [](Case& c) -> std::vector<double>& { return c.package.input_shaft_radius_m; }, "outer radius of each input shaft (IS1, IS2) across from its gears' synchronisers"));
  s.push_back(num("package.radial_clearance_mm", "mm", 0, kClosed, 20, kClosed, kMm, [](Case& c) -> double& { return c.package.radial_clearance_m; }, "radial clearance left between the sleeve and the input shaft"));
  s.push_back(num("package.sleeve_height_mm", "mm", 0, kClosed, 50, kClosed, kMm, [](Case& c) -> double& { return c.package.sleeve_height_m; }, "the sleeve's outer radius above the spline pitch radius R_I"));
  s.push_back(num("package.gear_hub_radius_mm", "mm", 0, kOpen, 200, kClosed, kMm, [](Case& c) -> double& { return c.package.gear_hub_radius_m; }, "outer radius of the idler's hub under its cones"));
  s.push_back(num("package.cone_layer_mm", "mm", 0, kOpen, 30, kClosed, kMm, [](Case& c) -> double& { return c.package.cone_layer_m; }, "radial thickness of one friction cone layer (ring, lining and cone)"));
  s.push_back(num("package.side_length_mm", "mm", 0, kOpen, 200, kClosed, kMm, [](Case& c) -> double& { return c.package.side_length_m; }, "axial room of the synchroniser's side, from the sleeve hub's face to the gear"));

  s.push_back(optional(num("vehicle.tyre_rolling_radius_mm", "mm", 100, kClosed, 1000, kClosed, kMm, [](Case& c) -> std::optional<double>& { return c.vehicle.tyre_rolling_radius_m; }, "dynamic rolling radius of the driven wheels: the engine speed of a drive cycle that logs none")));
  s.push_back(optional(num("vehicle.life_km", "km", 0, kOpen, 1e7, kClosed, 1e3, [](Case& c) -> std::optional<double>& { return c.vehicle.life_distance_m; }, "the distance the transmission is designed for: a drive cycle's counts over a life")));
  s.push_back(optional(num("lining.wear_coefficient_mm3_j", "mm^3/J", 0, kOpen, 1e-2, kClosed, 1e-9, [](Case& c) -> std::optional<double>& { return c.lining.wear_coefficient_m3_j; }, "energy-wear coefficient k_E of one friction pair (lining and counterface): volume worn per friction work")));
  s.push_back(optional(num("lining.coating_thickness_mm", "mm", 0, kOpen, 5, kClosed, kMm, [](Case& c) -> std::optional<double>& { return c.lining.coating_thickness_m; }, "the lining's thickness on each friction surface: worn through, the synchroniser's life ends")));
  s.push_back(optional(num("lining.reserve_new_mm", "mm", 0, kOpen, 5, kClosed, kMm, [](Case& c) -> std::optional<double>& { return c.lining.reserve_new_m; }, "axial wear reserve, new: the outer ring's face to the gear's clutch-body face with the ring seated under load")));
  s.push_back(optional(num("lining.reserve_min_mm", "mm", 0, kClosed, 5, kClosed, kMm, [](Case& c) -> std::optional<double>& { return c.lining.reserve_min_m; }, "the least wear reserve end of life leaves")));
  s.push_back(optional(num("lining.surface_step_mm", "mm", 0, kClosed, 20, kClosed, kMm, [](Case& c) -> std::optional<double>& { return c.lining.surface_step_m; }, "radial step between the stack's friction surfaces, spaced evenly about the mean cone radius (absent: every surface at it)")));
  s.push_back(optional(num("lining.engagements_per_km", "1/km", 0, kOpen, 100, kClosed, 1, [](Case& c) -> std::optional<double>& { return c.lining.engagements_per_km; }, "the gear's engagements per km where `life` is given no drive cycle, each priced as the design shift")));
  s.push_back(optional(num("lining.static_friction_rise_per_mm", "1/mm", 0, kClosed, 100, kClosed, 1e3, [](Case& c) -> std::optional<double>& { return c.lining.static_friction_rise_per_m; }, "the static cone friction's rise per mm of wear depth, standing in for the lost error angle (absent: 0, the worn cone releases as the new)")));
  s.push_back(optional(num("lining.dynamic_friction_change_per_mm", "1/mm", -100, kClosed, 100, kClosed, 1e3, [](Case& c) -> std::optional<double>& { return c.lining.dynamic_friction_change_per_m; }, "the dynamic cone friction's change per mm of wear depth, signed: capacity and blocking at the end of life (absent: 0)")));
  s.push_back(optional(num("lining.groove_flank_angle_deg", "deg", 0, kClosed, 80, kClosed, model::kRadPerDeg, [](Case& c) -> std::optional<double>& { return c.lining.groove_flank_angle_rad; }, "the lands' grooves' flank angle from the face's normal: worn a depth h, each land widens by h tan(angle) each side (absent: 0, square grooves)")));
  s.push_back(optional(num("lining.hot_body_heat_capacity_j_k", "J/K", 0, kOpen, 1e5, kClosed, 1, [](Case& c) -> std::optional<double>& { return c.lining.hot_body_heat_capacity_j_k; }, "heat capacity m c of the friction body the shifts heat most (the ring; a multi-cone's intermediate ring; a carbon lining's steel side)")));
  s.push_back(optional(num("lining.hot_body_conductance_w_k", "W/K", 0, kOpen, 1e4, kClosed, 1, [](Case& c) -> std::optional<double>& { return c.lining.hot_body_conductance_w_k; }, "heat transfer h A from that body to the oil between shifts")));
  s.push_back(optional(num("lining.hot_body_heat_share", "", 0, kOpen, 1, kClosed, 1, [](Case& c) -> std::optional<double>& { return c.lining.hot_body_heat_share; }, "fraction of the stack's friction work that heats that body (a carbon lining sends about 0.9 to the steel side)")));
  s.push_back(optional(num("lining.max_temperature_c", "degC", 0, kOpen, 1000, kClosed, 1, [](Case& c) -> std::optional<double>& { return c.lining.max_temperature_k; }, "the lining's temperature limit at the friction surface")));
  s.back().offset = 273.15;
  s.push_back(optional(num("lining.hot_body_effusivity_j_m2_k_s05", "J/(m^2 K s^0.5)", 0, kOpen, 1e6, kClosed, 1, [](Case& c) -> std::optional<double>& { return c.lining.hot_body_effusivity; }, "thermal effusivity sqrt(k rho c) of that body's face, for a shift's flash rise over its bulk (absent: the bulk alone)")));
  s.push_back(optional(num("lining.burst_shifts", "", 1, kClosed, 10000, kClosed, 1, [](Case& c) -> std::optional<double>& { return c.lining.burst_shifts; }, "design shifts in an abuse burst, as a rig runs them (a whole number)")));
  s.push_back(optional(num("lining.burst_interval_s", "s", 0, kOpen, 1e5, kClosed, 1, [](Case& c) -> std::optional<double>& { return c.lining.burst_interval_s; }, "the burst's interval, start to start")));

  s.push_back(optional(choice("envelope.shifts", +[](Case& c) -> model::ShiftSelection& { return c.envelope.shifts; }, "shifts into the gear the envelope covers (where the DCT has them)")));
  s.push_back(optional(num("envelope.upshift_weight", "", 0, kClosed, 1, kClosed, 1, [](Case& c) -> double& { return c.envelope.upshift_weight; }, "share of the shifts into the gear that are upshifts"), 0.5));
  s.push_back(list("envelope.engine_speeds_rpm", "rpm", 0, kOpen, 20000, kRpm, [](Case& c) -> std::vector<double>& { return c.envelope.engine_speeds_rad_s; }, "engine speeds of the operating envelope (none: no envelope)"));
  s.back().required = false;
  s.push_back(list("envelope.speed_weights", "", 0, kClosed, 1e6, 1, [](Case& c) -> std::vector<double>& { return c.envelope.speed_weights; }, "duty-cycle weight of each envelope speed (none: equal)"));
  s.back().required = false;
  s.push_back(list("envelope.oil_temps_c", "degC", -50, kClosed, 150, 1, [](Case& c) -> std::vector<double>& { return c.envelope.oil_temperatures_k; }, "oil temperatures of the operating envelope"));
  s.back().offset = 273.15;
  s.back().required = false;
  s.push_back(list("envelope.temp_weights", "", 0, kClosed, 1e6, 1, [](Case& c) -> std::vector<double>& { return c.envelope.temperature_weights; }, "duty-cycle weight of each envelope temperature (none: equal)"));
  s.back().required = false;
  s.push_back(optional(choice("envelope.friction", +[](Case& c) -> model::FrictionSelection& { return c.envelope.friction; }, "friction corners: nominal, ends (low and high by constraints.friction_scatter), all")));
  s.push_back(optional(integer("envelope.alignments", 1, 64, [](Case& c) -> int& { return c.envelope.alignments; }, "tooth alignments per envelope point, over one pitch"), 4));
  s.push_back(optional(num("envelope.time_limit_ms", "ms", 0, kOpen, 100000, kClosed, 1e-3, [](Case& c) -> std::optional<double>& { return c.envelope.time_limit_s; }, "every alignment of every envelope point engages within this")));
  s.push_back(optional(num("envelope.cold_below_c", "degC", -50, kClosed, 150, kClosed, 1, [](Case& c) -> std::optional<double>& { return c.envelope.cold_below_k; }, "envelope points below this oil temperature use envelope.cold_time_limit_ms")));
  s.back().offset = 273.15;
  s.push_back(optional(num("envelope.cold_time_limit_ms", "ms", 0, kOpen, 100000, kClosed, 1e-3, [](Case& c) -> std::optional<double>& { return c.envelope.cold_time_limit_s; }, "time limit of the cold envelope points")));

  s.push_back(optional(choice("solver.method", +[](Case& c) -> model::IntegrationMethod& { return c.solver.method; }, "integration method: CVODE's BDF (the reference) or one of ARKODE's diagonally implicit Runge-Kutta tables")));
  s.push_back(num("solver.relative_tolerance", "", 1e-12, kClosed, 1e-2, kClosed, 1, [](Case& c) -> double& { return c.solver.relative_tolerance; }, "integrator relative tolerance"));
  s.push_back(num("solver.max_time_s", "s", 0, kOpen, 100, kClosed, 1, [](Case& c) -> double& { return c.solver.max_time_s; }, "t_max: later is a timeout"));
  s.push_back(num("solver.max_step_ms", "ms", 0.01, kClosed, 1000, kClosed, 1e-3, [](Case& c) -> double& { return c.solver.max_step_s; }, "largest integrator step (below 0.01 ms only costs steps)"));
  s.push_back(num("solver.output_interval_ms", "ms", 0.001, kClosed, 1000, kClosed, 1e-3, [](Case& c) -> double& { return c.solver.output_interval_s; }, "trace sampling interval (widened where it would give more than 200000 samples over t_max)"));
  s.push_back(optional(integer("solver.max_steps", 100, 2000000, [](Case& c) -> int& { return c.solver.max_steps; }, "step budget of one engagement; more is a solver_failure"), 200000));
  // clang-format on
  return s;
}

std::string format_number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

} // namespace

const std::vector<KeySpec>& case_schema() {
  static const std::vector<KeySpec> schema = make_schema();
  return schema;
}

const KeySpec* find_key(std::string_view path) {
  for (const KeySpec& k : case_schema())
    if (k.path == path) return &k;
  return nullptr;
}

void KeySpec::set_si(model::Case& c, double si) const {
  if (optional_number) optional_number(c) = si;
  else number(c) = si;
}

bool KeySpec::accepts(double v) const {
  return std::isfinite(v) && (min_open ? v > min : v >= min) && (max_open ? v < max : v <= max);
}

std::optional<double> KeySpec::si(model::Case& c) const {
  if (optional_number) return optional_number(c);
  return number(c);
}

std::string KeySpec::text_of(model::Case& c) const {
  if (choice_get) return std::string(choices.at(choice_get(c)));
  return text ? text(c) : std::string();
}

bool KeySpec::set_text(model::Case& c, std::string_view value) const {
  if (choice_set) {
    const auto it = std::find(choices.begin(), choices.end(), value);
    if (it == choices.end()) return false;
    choice_set(c, static_cast<std::size_t>(it - choices.begin()));
    return true;
  }
  if (!choices.empty() && std::find(choices.begin(), choices.end(), value) == choices.end()) return false;
  if (text) text(c) = std::string(value);
  return true;
}

std::string accepted_range(const KeySpec& spec) {
  if (spec.kind == ValueKind::Text) {
    std::string out = "one of";
    for (std::size_t i = 0; i < spec.choices.size(); ++i) out += (i ? ", \"" : " \"") + std::string(spec.choices[i]) + "\"";
    return spec.choices.empty() ? "any text" : out;
  }
  if (spec.kind == ValueKind::Boolean) return "true or false";
  std::string out = (spec.min_open ? "(" : "[") + format_number(spec.min) + ", " + format_number(spec.max) +
                    (spec.max_open ? ")" : "]");
  if (spec.kind == ValueKind::Integer) out = "an integer in " + out;
  if (spec.kind == ValueKind::NumberList) out = "each in " + out;
  if (!spec.unit.empty()) out += " " + std::string(spec.unit);
  return out;
}

} // namespace syncopt::cases
