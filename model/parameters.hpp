#pragma once
// Parameters of one synchroniser engagement, SI units throughout (m, kg, s, N, Pa, rad, rad/s, K).
// Immutable inputs: the case loader (cases/) fills them, the simulator only reads them.
// Symbols in comments are those of shared/design/model.md.

#include <cmath>
#include <limits>
#include <string>

namespace syncopt::model {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kNotGiven = std::numeric_limits<double>::quiet_NaN();
inline bool given(double v) { return !std::isnan(v); }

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
  double max_sleeve_force_n = kNotGiven; ///< F_A as the case states it; see design_force_n()

  double piston_area_m2() const { return kPi * piston_diameter_m * piston_diameter_m / 4.0; }
  double hydraulic_force_limit_n() const { return supply_pressure_pa * piston_area_m2(); }
  /// F_A for the dimensionless torques: the case's value, else P_IN A_S.
  double design_force_n() const { return given(max_sleeve_force_n) ? max_sleeve_force_n : hydraulic_force_limit_n(); }
};

/// Sleeve, fork, rod and piston, moving axially (travel measured from neutral).
struct Sleeve {
  double mass_kg = 0;               ///< m_S
  double cone_contact_travel_m = 0; ///< x_c
  double second_free_travel_m = 0;  ///< x_h - (x_c + d_B / tan(beta)): the ring teeth
  double final_travel_m = 0;        ///< L_final = x_end - x_clr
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
  double reflected_inertia_kgm2 = 0; ///< I_FW
};

struct Detent {
  double force_n = 0;  ///< F_d0 at neutral, falling linearly to zero at travel_m
  double travel_m = 0; ///< x_d
};

struct Losses {
  double coulomb_force_n = 0;       ///< F_c
  double viscous_coefficient_ns_m = 0; ///< c_v
};

/// Transmission fluid: Walther (ASTM D341) viscosity from two points, linear density.
struct Oil {
  double temperature_k = 0;                   ///< sump temperature of this engagement
  double kinematic_viscosity_40c_m2_s = 0;    ///< nu_40
  double kinematic_viscosity_100c_m2_s = 0;   ///< nu_100
  double density_15c_kg_m3 = 0;               ///< rho_15
  double density_coefficient_per_k = 0;       ///< a_rho in rho = rho_15 (1 - a_rho (T - 15 C))
};

/// The shift: where it comes from, how fast, and the initial state where the case fixes it.
struct OperatingPoint {
  int previous_gear = 0;              ///< the active gear (its clutch closed) during preselection
  double engine_speed_rad_s = 0;      ///< w_e
  double initial_slip_rad_s = kNotGiven; ///< dw at t = 0; from the drag model's idle equilibrium when not given
  double alignment_rad = kNotGiven;   ///< psi_0 at the start of indexing; "ideal gap" when not given
};

/// How the drag torque on the target gear is modelled.
struct DragSetting {
  std::string model = "constant"; ///< "constant": |T_D| fixed, always opposing synchronisation
  double constant_torque_nm = 0;  ///< the constant's magnitude
};

struct SolverSettings {
  double relative_tolerance = 0;
  double max_time_s = 0;      ///< t_max: a run still going then is a `timeout`
  double max_step_s = 0;      ///< so that no short phase is stepped over unseen
  double output_interval_s = 0; ///< trace sampling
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
};

} // namespace syncopt::model
