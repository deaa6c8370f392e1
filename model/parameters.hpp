#pragma once
// Parameters of one synchroniser engagement, SI units throughout (m, kg, s, N, Pa, rad, rad/s, K).
// Immutable inputs: the case loader (cases/) fills them, the simulator only reads them.
// Symbols in comments are those of docs/model.md and docs/drag.md (the theory manual).

#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "syncopt/common/enum_names.hpp"
#include "syncopt/model/design_variables.hpp"

namespace syncopt::model {

inline constexpr double kPi = 3.14159265358979323846;
/// rad/s in one rpm, and rpm in one rad/s: every conversion at the boundary uses these two.
inline constexpr double kRadSPerRpm = 2.0 * kPi / 60.0, kRpmPerRadS = 60.0 / (2.0 * kPi);
/// rad in one degree, and degrees in one rad: an angle said in degrees at the boundary.
inline constexpr double kRadPerDeg = kPi / 180.0, kDegPerRad = 180.0 / kPi;
/// m/s in one km/h (a drive cycle's vehicle speed at the boundary).
inline constexpr double kMetresPerSecondPerKmh = 1.0 / 3.6;
/// NaN in a result: a quantity the run did not reach (an input that may be absent is a std::optional).
inline constexpr double kNotGiven = std::numeric_limits<double>::quiet_NaN();
inline bool given(double v) { return !std::isnan(v); }
inline bool given(const std::optional<double>& v) { return v.has_value(); }

/// The case file's choices, as enums: each has its file names, in enum order, in enum_names(E)
/// (common/enum_names.hpp), so the loader, the writers and messages share one spelling.
using common::name_of;
using common::parse_choice;

/// How the drag torque on the target gear is modelled.
enum class DragModel {
  Full,     ///< drag.md's model: every switched-on component, speed and temperature dependent
  Constant, ///< |T_D| fixed, always opposing synchronisation (the paper's validation runs)
};
constexpr std::array<std::string_view, 2> enum_names(DragModel) { return {"full", "constant"}; }

/// Film closure of an open wet clutch pack (drag.md section 3).
enum class FilmModel {
  Area, ///< smooth area-fraction closure
  Yuan, ///< Yuan's flow-limited wetted radius with the capillary term
};
constexpr std::array<std::string_view, 2> enum_names(FilmModel) { return {"area", "yuan"}; }

/// Which shifts into a gear an operating envelope covers.
enum class ShiftSelection { Down, Up, Both };
constexpr std::array<std::string_view, 3> enum_names(ShiftSelection) { return {"down", "up", "both"}; }

/// Which friction corners an operating envelope covers.
enum class FrictionSelection {
  Nominal, ///< nominal coefficients only
  Ends,    ///< low and high, by constraints.friction_scatter
  All,     ///< low, nominal and high
};
constexpr std::array<std::string_view, 3> enum_names(FrictionSelection) { return {"nominal", "ends", "all"}; }

/// Electro-hydraulic shift actuator (model.md section 2).
struct Actuator {
  double supply_pressure_pa = 0;         ///< P_IN, gauge
  double piston_diameter_m = 0;          ///< D_S
  double solenoid_delay_s = 0;           ///< tau of P_S = P_IN (1 - exp(-t/tau))
  double apply_orifice_diameter_m = 0;   ///< D_CV1
  double vent_orifice_diameter_m = 0;    ///< D_CV2
  double discharge_coefficient = 0;      ///< C_D
  double leakage_gap_m = 0;              ///< c_RS
  double bulk_modulus_pa = 0;            ///< B (effective)
  double dead_volume_m3 = 0;             ///< V0 per chamber
  std::optional<double> max_sleeve_force_n; ///< F_A as the case states it; see design_force_n()

  double piston_area_m2() const { return kPi * piston_diameter_m * piston_diameter_m / 4.0; }
  double hydraulic_force_limit_n() const { return supply_pressure_pa * piston_area_m2(); }
  /// F_A for the dimensionless torques: the case's value, else P_IN A_S.
  double design_force_n() const { return max_sleeve_force_n.value_or(hydraulic_force_limit_n()); }
};

/// Sleeve, fork, rod and piston, moving axially (travel measured from neutral).
struct Sleeve {
  double mass_kg = 0;               ///< m_S
  double cone_contact_travel_m = 0; ///< x_c
  double second_free_travel_m = 0;  ///< x_h - (x_c + d_B / tan(beta)): the ring teeth
  double final_travel_m = 0;        ///< L_final = x_end - x_clr
  /// x_0, where the engagement starts: 0 at neutral, or the other side's engaged position
  /// (minus its travel, <= -x_d) when the sleeve crosses from its other gear (docs/model.md (M47)).
  /// Not a case key: the transmission's envelope sets it per shift.
  double start_travel_m = 0;
};

/// Blocker ring.
struct Ring {
  double mass_kg = 0;        ///< m_R
  double inertia_kgm2 = 0;   ///< I_R
  double spline_friction = 0;///< mu_R, sleeve splines sliding over the ring teeth
};

/// Friction cone(s) between ring and gear.
struct Cone {
  double angle_rad = 0;          ///< alpha, half angle
  double mean_radius_m = 0;      ///< R_C
  double land_semi_width_m = 0;  ///< b, semi-width of one land of the grooved cone
  int land_count = 1;            ///< n_L
  double residual_film_m = 0;    ///< h_0, film left at contact
  double face_width_m = 0;       ///< w_cone, axial width of the friction face
  double friction_dynamic = 0;   ///< mu_C
  double friction_static = 0;    ///< mu_C,S
  int count = 1;                 ///< n_c, friction surfaces (single, double, triple cone)
};

/// Blocking (ring) and indexing (gear) chamfers; both share angle, pitch radius and friction.
struct Chamfer {
  double angle_rad = 0;             ///< beta, roof half-angle from the axial direction
  double pitch_radius_m = 0;        ///< R_I
  double friction = 0;              ///< mu_I
  double blocking_overlap_m = 0;    ///< d_B, at R_I; the ring lug play is d_B / R_I
  double gear_overlap_m = 0;        ///< w_gc, largest circumferential overlap of gear chamfers
  double tip_land_half_width_m = 0; ///< e_tip
  int teeth = 1;                    ///< z
};

/// The free (target) gear with everything geared to it.
struct Gear {
  int number = 0;                ///< gear being engaged
  std::optional<double> reflected_inertia_kgm2; ///< I_FW; from the transmission when not given (see reflected_inertia())
};

struct Detent {
  double force_n = 0;  ///< F_d0 at neutral, falling linearly to zero at travel_m
  double travel_m = 0; ///< x_d
};

struct Losses {
  double coulomb_force_n = 0;       ///< F_c
  double viscous_coefficient_ns_m = 0; ///< c_v
};

/// Transmission fluid: Walther (ASTM D341) viscosity from two points, or a Vogel fit when a
/// third, cold point is given; density linear in temperature.
struct Oil {
  double temperature_k = 0;                   ///< sump temperature of this engagement
  double kinematic_viscosity_40c_m2_s = 0;    ///< nu_40
  double kinematic_viscosity_100c_m2_s = 0;   ///< nu_100
  std::optional<double> cold_point_k;          ///< optional third point for a Vogel fit
  std::optional<double> kinematic_viscosity_cold_m2_s;
  double density_15c_kg_m3 = 0;               ///< rho_15
  double density_coefficient_per_k = 0;       ///< a_rho in rho = rho_15 (1 - a_rho (T - 15 C))
  double heat_capacity_j_kgk = 0;             ///< c_p (clutch film heating)
  double conductivity_w_mk = 0;               ///< k (clutch film heating)
  double surface_tension_n_m = 0;             ///< sigma (capillary term of the "yuan" clutch film)
  double contact_angle_cos = 1;               ///< cos(theta) of the meniscus
  bool operator==(const Oil&) const = default;
};

/// One wet clutch pack, open during preselection: drum at engine speed, hub on its input shaft.
struct ClutchPack {
  double inner_radius_m = 0;   ///< r_i of the friction lining
  double outer_radius_m = 0;   ///< r_o
  int interfaces = 0;          ///< N_int friction interfaces (2 per lined plate)
  double clearance_m = 0;      ///< h, per interface
  double open_flow_m3_s = 0;   ///< cooling flow to the open pack, shared by its interfaces
  double groove_factor = 1;    ///< k_g, land-area factor of grooved plates
  double mist_ratio = 0;       ///< m, viscosity ratio of the aerated zone
  FilmModel film_model = FilmModel::Area;
  bool film_heating = true;    ///< lumped shear heating of the film (cold start)
  double hub_inertia_kgm2 = 0; ///< hub and plates turning with the input shaft
  bool operator==(const ClutchPack&) const = default;
};

/// A generic 6-speed wet DCT (drag.md sections 1.2, 8): the layout, ratios, inertias and
/// every drag source. Gear g (1-based) is element g-1 of each per-gear list.
struct Transmission {
  std::vector<double> gear_ratios;         ///< i_g = z_idler / z_pinion (input / output speed)
  std::vector<double> final_drives;        ///< FD of the output shaft carrying gear g
  std::vector<double> gear_shaft;          ///< 1: inner shaft IS1 (outer clutch K1); 2: outer shaft IS2 (K2)
  std::vector<double> idler_inertia_kgm2;  ///< each idler (free gear) on its output shaft
  std::vector<double> idler_pitch_radius_m;///< for churning and windage
  std::vector<double> idler_dipped;        ///< 1: dips into the sump (churning), 0: not
  double pinion_inertia_kgm2 = 0;          ///< each fixed pinion on an input shaft
  double inner_shaft_inertia_kgm2 = 0;     ///< IS1 (solid)
  double outer_shaft_inertia_kgm2 = 0;     ///< IS2 (hollow)
  double idle_engine_speed_rad_s = 0;      ///< lower end of the drag maps
  double max_engine_speed_rad_s = 0;       ///< upper end of the drag maps
  ClutchPack clutch1;                      ///< K1, outer pack, drives IS1
  ClutchPack clutch2;                      ///< K2, inner pack, drives IS2
  double couette_inner_radius_m = 0;       ///< R1, outside of IS1
  double couette_outer_radius_m = 0;       ///< R2, bore of IS2
  double couette_length_m = 0;             ///< oil-filled length
  double support_f0 = 0;                   ///< Palmgren f0 of the deep-groove ball supports
  std::vector<double> inner_shaft_support_dm_m; ///< pitch diameters of IS1's supports
  std::vector<double> outer_shaft_support_dm_m; ///< of IS2's supports
  double needle_f0 = 0;                    ///< Palmgren f0 of the needle bearings
  std::vector<double> intershaft_needle_dm_m;   ///< needles between IS1 and IS2
  double idler_needle_dm_m = 0;            ///< each idler's needle bearing
  double churning_immersion_m = 0;         ///< h, from the tooth tip
  double churning_face_width_m = 0;        ///< b
  double sump_volume_m3 = 0;               ///< V0
  double windage_multiplier = 1;           ///< teeth / periphery over the free disk
  double windage_gas_density_kg_m3 = 0;    ///< air or oil mist
  double windage_gas_viscosity_m2_s = 0;

  bool operator==(const Transmission&) const = default;
  int gear_count() const { return static_cast<int>(gear_ratios.size()); }
  int shaft_of(int gear) const { return static_cast<int>(gear_shaft.at(gear - 1)); }
  /// a_g, gear g's output shaft to the input shafts: the idler's and its pinion's pitch radii,
  /// r_2 (1 + 1 / i_g) (model.md (M36)).
  double centre_distance_m(int gear) const {
    return idler_pitch_radius_m.at(gear - 1) * (1.0 + 1.0 / gear_ratios.at(gear - 1));
  }
};

/// Which drag sources are on (each switchable for studies).
struct DragComponents {
  bool clutch = true;
  bool couette = true;
  bool bearings = true;
  bool churning = true;
  bool windage = true;
  bool operator==(const DragComponents&) const = default;
};

/// The shift: where it comes from, how fast, and the initial state where the case fixes it.
struct OperatingPoint {
  int previous_gear = 0;              ///< the active gear (its clutch closed) during preselection
  double engine_speed_rad_s = 0;      ///< w_e
  std::optional<double> initial_slip_rad_s; ///< dw at t = 0; from the drag model's idle equilibrium when not given
  std::optional<double> alignment_rad; ///< psi_0 at the start of indexing; "ideal gap" when not given
  bool operator==(const OperatingPoint&) const = default;
};

/// How the drag torque on the target gear is modelled.
struct DragSetting {
  DragModel model = DragModel::Full;
  double constant_torque_nm = 0;  ///< the constant's magnitude
  DragComponents components;
  bool operator==(const DragSetting&) const = default;
};

/// The integrator of the engagement's modes (docs/decisions.md, Speed 13): SUNDIALS CVODE's
/// variable-order BDF, the reference, or ARKODE's diagonally implicit Runge-Kutta tables (the
/// number gives stages, order and embedded order; L2SA: L-stable, stiffly accurate).
enum class IntegrationMethod {
  Bdf,        ///< CVODE, BDF orders 1-5
  Esdirk547,  ///< ESDIRK547L2SA_7_4_5
  Esdirk436,  ///< ESDIRK436L2SA_6_3_4
  Esdirk325,  ///< ESDIRK325L2SA_5_2_3
  Ark548,     ///< ARK548L2SA_DIRK_8_4_5
  Kvaerno745, ///< KVAERNO_7_4_5
  Sdirk534,   ///< SDIRK_5_3_4
};
constexpr std::array<std::string_view, 7> enum_names(IntegrationMethod) {
  return {"bdf", "esdirk547", "esdirk436", "esdirk325", "ark548", "kvaerno745", "sdirk534"};
}

struct SolverSettings {
  IntegrationMethod method = IntegrationMethod::Bdf;
  double relative_tolerance = 0;
  double max_time_s = 0;      ///< t_max: a run still going then is a `timeout`
  double max_step_s = 0;      ///< so that no short phase is stepped over unseen
  double output_interval_s = 0; ///< trace sampling
  int max_steps = 200000;       ///< step budget of one engagement: more is a `solver_failure`
  bool operator==(const SolverSettings&) const = default;
};

/// Most trace samples one engagement may record (about 20 MB); the case loader refuses a
/// sampling interval that would need more over t_max.
inline constexpr double kMaxTraceSamples = 200000;
/// Most mode changes (events) one engagement may take: a guard against a zero-time event loop.
inline constexpr long kMaxEvents = 10000;

/// What a design must satisfy (constraints/), per gear: margins as fractions of each limit,
/// the friction scatter band, thermal limits of the ring material, and the operating range of
/// the drag map.
struct DesignRequirements {
  double lock_margin = 0;      ///< cone_lock: mu_C,S / sin(alpha) <= 1 - margin
  double blocking_margin = 0;  ///< blocking: T_B / T_C <= 1 - margin
  double sync_margin = 0;      ///< sync_capacity: T_D,opp <= (1 - margin) T_C,max
  double block_out_margin = 0; ///< block_out: T_D,theta <= (1 - margin) T_B,max
  double indexing_margin = 0;  ///< indexing: |T_D| <= (1 - margin) T_I,max
  double friction_scatter = 0; ///< friction coefficients vary by +- this fraction
  double max_specific_work_j_m2 = 0;  ///< per friction surface
  double max_specific_power_w_m2 = 0; ///< mean over synchronisation, per surface
  double max_cone_pressure_pa = 0;    ///< the lining's allowed contact pressure (cone_pressure)
  std::optional<double> severe_engine_speed_rad_s; ///< a kick-down: the design shift at this speed
  std::vector<double> oil_temperatures_k;       ///< of the drag map
  int map_speeds = 0;                           ///< engine speeds of the drag map
  int check_alignments = 8; ///< tooth alignments over one pitch the design shift must engage at (besides the extremes)
  int alignment_scan = 240; ///< alignments over one pitch that locate the failing bands (constraints/alignment_bands)
  double max_failing_alignment_fraction = 0.01; ///< of the pitch at which a shift may fail (tip stall, a flank held)
  bool operator==(const DesignRequirements&) const = default;
};

/// Where one direction's shifts into a gear start its sleeve (docs/model.md (M47)): at neutral,
/// or across from the sleeve's other gear, engaged x_0 before neutral. Not a case key: the
/// transmission check sets it from the cycle.
struct ShiftStart {
  int from_gear = 0;     ///< the sleeve's other gear it leaves engaged; 0: neutral
  double travel_m = 0;   ///< x_0: 0, or minus the other gear's travel
  bool operator==(const ShiftStart&) const = default;
};

/// The operating points a robust design must serve (design/envelope): a grid of the shifts into
/// the gear, engine speeds, oil temperatures and friction corners, each axis weighted (a duty
/// cycle); a point's weight is the product of its axes' weights. Empty speeds: no envelope.
struct OperatingEnvelope {
  ShiftSelection shifts = ShiftSelection::Both; ///< where the DCT has that shift
  double upshift_weight = 0.5;             ///< share of the shifts into the gear that are upshifts
  std::vector<double> engine_speeds_rad_s;
  std::vector<double> speed_weights;       ///< one per speed; empty: equal
  std::vector<double> oil_temperatures_k;
  std::vector<double> temperature_weights; ///< one per temperature; empty: equal
  FrictionSelection friction = FrictionSelection::Nominal;
  int alignments = 4;                      ///< tooth alignments per point, over one pitch
  std::optional<double> time_limit_s;       ///< every alignment of every point engages within this
  std::optional<double> cold_below_k;       ///< points colder than this use cold_time_limit_s
  std::optional<double> cold_time_limit_s;
  ShiftStart upshift_start, downshift_start; ///< neutral unless the transmission's cycle crosses the sleeve (M47)
  bool empty() const { return engine_speeds_rad_s.empty(); }
  bool operator==(const OperatingEnvelope&) const = default;
};

/// Bounds of the design variables and the package (constraints/geometry, optim/).
struct DesignBounds {
  std::array<double, kDesignVariableCount> min_si{}, max_si{}; ///< per design variable (design_variables.hpp), SI
  double& min(DesignVariable v) { return min_si[index_of(v)]; }
  double& max(DesignVariable v) { return max_si[index_of(v)]; }
  double min(DesignVariable v) const { return min_si[index_of(v)]; }
  double max(DesignVariable v) const { return max_si[index_of(v)]; }
  double radius_ratio_min = 0, radius_ratio_max = 0; ///< R_I / R_C
  double max_sleeve_travel_m = 0;                    ///< package
  /// The actuator's range where optimise --transmission varies it (docs/model.md (M48)): one
  /// supply pressure per half, one piston per synchroniser. Absent (each pair or neither): the
  /// case's value, fixed. A gear's own optimise keeps them fixed (a half's or a sleeve's part).
  std::optional<double> supply_pressure_min_pa, supply_pressure_max_pa;
  std::optional<double> piston_diameter_min_m, piston_diameter_max_m;
};

/// The room a gear's synchroniser has in the gearbox (model.md section 14): radially between the
/// input shaft across from it and the idler's hub under its cones, axially between the sleeve
/// hub's face and the gear.
struct PackageSpace {
  std::vector<double> input_shaft_radius_m; ///< r_in of each input shaft (IS1, IS2) across from its gears' synchronisers
  double radial_clearance_m = 0;  ///< c_r, left between the sleeve and the input shaft
  double sleeve_height_m = 0;     ///< h_S, the sleeve's outer radius above the spline pitch radius R_I
  double gear_hub_radius_m = 0;   ///< r_hub, the idler's hub under its cones (over its needle bearing)
  double cone_layer_m = 0;        ///< t_c, radial thickness of one friction cone layer (ring, lining, cone)
  double side_length_m = 0;       ///< L_side, axial room of this side: the sleeve hub's face to the gear
  bool operator==(const PackageSpace&) const = default;
};

/// The vehicle the transmission drives, for a drive cycle (duty/, model.md section 13): where the
/// trace logs no engine speed it follows from the road speed, and the counts per km scale to a life.
struct Vehicle {
  std::optional<double> tyre_rolling_radius_m; ///< r_tyre, the driven wheels' dynamic rolling radius
  std::optional<double> life_distance_m;       ///< the distance the transmission is designed for
  bool operator==(const Vehicle&) const = default;
};

/// The cone stack's lining and its life (life/, docs/model.md section 18). Absent (no
/// `[lining]`), no life is judged; given, the first four go together.
struct Lining {
  std::optional<double> wear_coefficient_m3_j; ///< k_E of one friction pair (lining and counterface): volume worn per friction work
  std::optional<double> coating_thickness_m;   ///< the lining's thickness: worn through, the pair ends
  std::optional<double> reserve_new_m;         ///< axial wear reserve with the ring seated under load, new
  std::optional<double> reserve_min_m;         ///< the least reserve end of life leaves
  std::optional<double> surface_step_m;        ///< radial step between the stack's friction surfaces about R_C (absent: 0)
  std::optional<double> engagements_per_km;    ///< the gear's engagements per km where no drive cycle is given (each as its design shift)
  std::optional<double> static_friction_rise_per_m; ///< d mu_C,S / d h: the static friction's rise per metre of wear depth (absent: 0)
  std::optional<double> dynamic_friction_change_per_m; ///< d mu_C / d h: the dynamic friction's change per metre of wear depth, signed (absent: 0)
  std::optional<double> groove_flank_angle_rad;     ///< the grooves' flank from the face's normal: a land widens by h tan of it each side (absent: 0)
  // The hot friction body over a burst of shifts (docs/model.md (M54)-(M56), (M60)); all four or none.
  std::optional<double> hot_body_heat_capacity_j_k; ///< C = m c of the body the friction heats most
  std::optional<double> hot_body_conductance_w_k;   ///< G = h A from it to the oil
  std::optional<double> hot_body_heat_share;        ///< of the stack's friction work that heats it
  std::optional<double> max_temperature_k;          ///< the lining's temperature limit at its surface
  std::optional<double> hot_body_effusivity;        ///< sqrt(k rho c), W s^0.5 / (m^2 K), for the flash (absent: the bulk alone)
  std::optional<double> burst_shifts;               ///< design shifts in a burst, a whole number (with burst_interval_s)
  std::optional<double> burst_interval_s;           ///< start to start
  bool hot_body_given() const { return hot_body_heat_capacity_j_k.has_value(); }
  bool given() const { return wear_coefficient_m3_j.has_value(); }
  bool operator==(const Lining&) const = default;
};

/// Everything one engagement of one gear needs.
struct Case {
  std::string name;
  Actuator actuator;
  Sleeve sleeve;
  Ring ring;
  Cone cone;
  Chamfer chamfer;
  Gear gear;
  Detent detent;
  Losses losses;
  Oil oil;
  OperatingPoint operating;
  DragSetting drag;
  SolverSettings solver;
  Transmission transmission;
  DesignRequirements requirements;
  DesignBounds bounds;
  OperatingEnvelope envelope;
  PackageSpace package;
  Vehicle vehicle;
  Lining lining;
};

} // namespace syncopt::model
