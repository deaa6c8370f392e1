#pragma once
// DCT kinematics during preselection (drag.md 1.2, 7.3): the speeds of a shift, the drag on the
// idle input shaft summed from its components and reflected to the target gear, the idle
// equilibrium speed, and the reflected inertia of each gear.

#include "syncopt/model/parameters.hpp"

namespace syncopt::model {

/// The speeds of one shift from `previous` (its clutch closed) to `target` at engine speed w_e.
struct ShiftKinematics {
  int target = 0, previous = 0;
  double engine_rad_s = 0;
  double differential_rad_s = 0; ///< w_diff = w_e / (i_a FD_a)
  double output_rad_s = 0;       ///< w_o of the target gear's output shaft (the sleeve)
  double sync_shaft_rad_s = 0;   ///< idle-shaft speed at the end of synchronisation

  /// Slip dw = w_G - w_o for an idle-shaft speed, and back.
  double slip_of(const Transmission& t, double shaft_rad_s) const;
  double shaft_of(const Transmission& t, double slip_rad_s) const;
};
ShiftKinematics shift_kinematics(const Transmission& t, int target, int previous, double engine_rad_s);
/// The same from the road: the differential at `differential_rad_s` (the wheels, v / r_tyre) and
/// the engine at w_e, whatever gear drives (`previous` 0: neutral, the clutches open). A drive
/// cycle's engagement (duty/) is placed by these, not by a gear ratio.
ShiftKinematics road_kinematics(const Transmission& t, int target, int previous, double engine_rad_s,
                                double differential_rad_s);

/// Signed drag on the target gear [N m] (positive accelerates it), by component.
struct DragBreakdown {
  double clutch = 0;
  double couette = 0;
  double support_bearings = 0;
  double intershaft_needles = 0;
  double idler_needles = 0;
  double churning = 0;
  double windage = 0;
  double film_temperature_k = 0; ///< of the open clutch

  double total() const {
    return clutch + couette + support_bearings + intershaft_needles + idler_needles + churning + windage;
  }
};

/// Drag on the target gear at idle-shaft speed `shaft_rad_s` (T_D = i_k T_shaft).
DragBreakdown gear_drag(const Transmission& t, const Oil& oil, const DragComponents& on, const ShiftKinematics& k,
                        double shaft_rad_s, double oil_temperature_k);

/// The idle equilibrium speed of the free input shaft: the sign change of T_shaft on [0, 2 w_e]
/// by bisection. NaN if T_shaft has no sign change there.
double idle_shaft_speed_rad_s(const Transmission& t, const Oil& oil, const DragComponents& on, const ShiftKinematics& k,
                              double oil_temperature_k);

/// I_FW of gear g: i_g^2 (J_IS + J_hub + sum J_pinions) + sum over the half's idlers J_m (i_g / i_m)^2.
double reflected_inertia_kgm2(const Transmission& t, int gear);

/// The case's I_FW: as given, else from the transmission.
double reflected_inertia_kgm2(const Case& c);

} // namespace syncopt::model
