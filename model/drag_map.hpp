#pragma once
// Drag maps (model.md section 8, drag.md 1.2): for a gear, every shift into it (up from the gear
// below, down from the gear above, where that gear is on the other input shaft), engine speeds
// from idle to the maximum and the given oil temperatures; at each point the largest drag that
// opposes synchronisation along the path from the idle equilibrium to synchronism.

#include <vector>

#include "syncopt/model/dct_drag.hpp"
#include "syncopt/model/parameters.hpp"

namespace syncopt::model {

struct DragMapPoint {
  int gear = 0;
  int previous_gear = 0;
  bool upshift = false;          ///< previous_gear < gear
  double engine_rad_s = 0;
  double oil_temperature_k = 0;
  double idle_shaft_rad_s = 0;   ///< the free shaft's equilibrium before the shift
  double initial_slip_rad_s = 0; ///< dw_0
  double peak_opposing_nm = 0;   ///< max over the path of s T_D (positive: opposes synchronisation)
  double peak_slip_rad_s = 0;    ///< where along the path the peak lies
  double end_opposing_nm = 0;    ///< s T_D at synchronism (dw = 0)
  double pi_d = 0;               ///< peak_opposing / (F_A R_C) with the gear's design
  DragBreakdown breakdown;       ///< signed components at the peak
  bool valid = true;             ///< false: no idle equilibrium (reported, not mapped)
};

/// The shifts into `gear` a DCT can make (from gear-1 and gear+1 on the other shaft).
std::vector<int> previous_gears(const Transmission& t, int gear);

/// One point: the shift previous -> c.gear.number at engine speed and oil temperature.
DragMapPoint drag_map_point(const Case& c, int previous, double engine_rad_s, double oil_temperature_k);

/// The same for a shift placed by its kinematics (road_kinematics: a drive cycle's engagement).
DragMapPoint drag_path_point(const Case& c, const ShiftKinematics& k, double oil_temperature_k);

/// The gear's map: every shift into it x `speed_count` engine speeds from idle to maximum x the
/// temperatures.
std::vector<DragMapPoint> drag_map(const Case& c, const std::vector<double>& oil_temperatures_k, int speed_count);

} // namespace syncopt::model
