#pragma once
// The drag sources of drag.md sections 3-6, each a small function of speeds and oil state
// returning a torque magnitude [N m] (the DCT kinematics give the signs). SI throughout.

#include "syncopt/model/parameters.hpp"

namespace syncopt::model::drag {

/// Smoothed sign tanh(x / 0.5 rad/s) of drag.md 1.2.
double smooth_sign(double speed_rad_s);

/// Palmgren no-load moment M0 (drag.md 3.1, SI form), with the low-speed branch 160e-7 f0 dm^3
/// joined by a smooth maximum so finite differences see no step.
double bearing_torque_nm(double f0, double pitch_diameter_m, double nu_m2_s, double speed_rad_s);

/// Couette flow between concentric cylinders (drag.md 4.1-4.2): laminar torque times the
/// Bilgen-Boulos enhancement max(1, E(Re)).
double couette_torque_nm(double inner_radius_m, double outer_radius_m, double length_m, double mu_pa_s,
                         double nu_m2_s, double relative_speed_rad_s);

/// Open wet clutch pack at one temperature (drag.md 5.1-5.4): the whole pack's torque for hub
/// and drum speeds, "area" closure or Yuan's flow-limited radius with the capillary term.
double clutch_pack_torque_isothermal_nm(const ClutchPack& pack, double mu_pa_s, double rho_kg_m3, double hub_rad_s,
                                        double drum_rad_s, double capillary_pressure_pa);

struct ClutchDrag {
  double torque_nm = 0;
  double film_temperature_k = 0;
};
/// With the lumped film heating of drag.md 5.5 when the pack asks for it.
ClutchDrag clutch_pack_torque_nm(const ClutchPack& pack, const Oil& oil, double sump_temperature_k, double hub_rad_s,
                                 double drum_rad_s);

/// Churning of a dipped gear (Changenet & Velex 2007, drag.md 6.1).
double churning_torque_nm(double pitch_radius_m, double face_width_m, double immersion_m, double sump_volume_m3,
                          double rho_kg_m3, double nu_m2_s, double speed_rad_s);

/// Windage: the free-disk baseline of drag.md 6.2 times a teeth multiplier.
double windage_torque_nm(double radius_m, double multiplier, double gas_density_kg_m3, double gas_nu_m2_s,
                         double speed_rad_s);

} // namespace syncopt::model::drag
