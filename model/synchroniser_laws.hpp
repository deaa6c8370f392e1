#pragma once
// The force and torque laws of the synchroniser (model.md sections 2-4, 7), as small pure
// functions in SI units. The engagement simulator composes them; tests check each by hand.

#include <cmath>

#include "syncopt/model/parameters.hpp"

namespace syncopt::model::laws {

/// The sleeve speed over which the Coulomb loss's smooth sign rises to its full value (M11).
inline constexpr double kLossSpeedScaleMs = 1e-4;

/// Smooth sign x / sqrt(x^2 + eps^2): zero at rest, so every held state needs its own mode.
inline double smooth_sign(double x, double eps) { return x / std::sqrt(x * x + eps * eps); }

/// sgn(dp) sqrt(|dp|) regularised as dp / (dp^2 + dp_t^2)^(1/4): finite slope at zero for Newton.
inline double signed_sqrt(double dp_pa, double transition_pa) {
  return dp_pa / std::sqrt(std::sqrt(dp_pa * dp_pa + transition_pa * transition_pa));
}

/// Orifice flow C_D (pi D^2 / 4) sgn(dP) sqrt(2 |dP| / rho) [m^3/s].
double orifice_flow_m3_s(double discharge_coefficient, double diameter_m, double dp_pa, double density_kg_m3);

/// Piston leakage to exhaust C_D pi D_S c_RS sgn(dP) sqrt(2 |dP| / rho) [m^3/s].
double leakage_flow_m3_s(const Actuator& a, double dp_pa, double density_kg_m3);

/// Effective bulk modulus with the cavitation floor P_cav = -0.1 MPa: softened only while the
/// chamber is emptying (net inflow negative), so refilling from the floor is not blocked.
double effective_bulk_modulus_pa(double bulk_modulus_pa, double pressure_pa, double net_inflow_m3_s);

/// The apply chamber's pressure with the piston at rest once the solenoid has opened fully: the
/// inflow through the apply orifice from P_IN equals the piston leakage (M5, M7 with v = 0), so
/// the settled sleeve force is this times A_S (the vent chamber settles at 0). The largest force
/// a held sleeve reaches.
double settled_apply_pressure_pa(const Actuator& a, double density_kg_m3);

/// Solenoid output pressure P_IN (1 - exp(-t / tau)).
double solenoid_pressure_pa(const Actuator& a, double t_s);

/// Detent force, resisting a sleeve leaving neutral: F_d0 at neutral falling linearly to zero at
/// x_d (M10); mirrored for a sleeve arriving from the other side, which the groove pulls in (M47).
double detent_force_n(const Detent& d, double x_m);

/// Losses F_c sgn_s(v) + c_v v.
double loss_force_n(const Losses& l, double v_m_s);

/// Oil film height between the cones before contact, h_0 + (x_c - x) sin(alpha).
double film_height_m(const Cone& c, const Sleeve& s, double x_m);

/// Squeeze-film force n_L 16 pi eta R_C b^3 v sin^2(alpha) / h^3 (Paffoni et al. 1997).
double squeeze_film_force_n(const Cone& c, double eta_pa_s, double v_m_s, double h_m);

/// Viscous torque of the gear on the ring before contact, n_c n_L 4 pi eta R_C^3 b rel / h.
double viscous_cone_torque_nm(const Cone& c, double eta_pa_s, double relative_speed_rad_s, double h_m);

/// n_c R_C / sin(alpha): the cone torque per unit friction coefficient and axial force [m].
inline double cone_lever_m(const Cone& c) { return c.count * c.mean_radius_m / std::sin(c.angle_rad); }

/// Chamfer torque factor k = (1 - mu_e tan b) / (tan b + mu_e): T = k F R_I (M16).
inline double chamfer_factor(double angle_rad, double effective_friction) {
  const double t = std::tan(angle_rad);
  return (1.0 - effective_friction * t) / (t + effective_friction);
}

/// Pi_C = n_c mu_C / sin(alpha) (M23; the paper's eq 25).
inline double pi_cone(const Cone& c) { return c.count * c.friction_dynamic / std::sin(c.angle_rad); }

/// Pi_I = k(beta, mu_I) R_I / R_C with the forward factor (M24; the paper's eq 25b).
inline double pi_index(const Chamfer& ch, const Cone& c) {
  return chamfer_factor(ch.angle_rad, ch.friction) * ch.pitch_radius_m / c.mean_radius_m;
}

/// t_sync = |dw_c| I_FW / (T_C - s T_D), held axial force, constant drag (M26; the paper's eq 23 corrected).
inline double analytic_sync_time_s(double initial_slip_rad_s, double inertia_kgm2, double cone_torque_nm,
                                   double drag_torque_nm) {
  const double s = initial_slip_rad_s < 0 ? -1.0 : 1.0;
  return std::abs(initial_slip_rad_s) * inertia_kgm2 / (cone_torque_nm - s * drag_torque_nm);
}

/// t_block = sqrt(2 delta (I_FW + I_R) / (T_B - T_D,theta)), m_S -> 0 (M27; the paper's eq 24 corrected).
inline double analytic_unblock_time_s(double ring_angle_rad, double inertia_kgm2, double blocking_torque_nm,
                                      double opposing_drag_nm) {
  return std::sqrt(2.0 * ring_angle_rad * inertia_kgm2 / (blocking_torque_nm - opposing_drag_nm));
}

} // namespace syncopt::model::laws
