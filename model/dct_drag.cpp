#include "syncopt/model/dct_drag.hpp"

#include <cmath>

#include "syncopt/model/drag_components.hpp"
#include "syncopt/model/oil.hpp"

namespace syncopt::model {

double ShiftKinematics::slip_of(const Transmission& t, double shaft_rad_s) const {
  return shaft_rad_s / t.gear_ratios.at(target - 1) - output_rad_s;
}

double ShiftKinematics::shaft_of(const Transmission& t, double slip_rad_s) const {
  return t.gear_ratios.at(target - 1) * (output_rad_s + slip_rad_s); // (D3), w_G = w_o + dw
}

ShiftKinematics shift_kinematics(const Transmission& t, int target, int previous, double engine_rad_s) {
  return road_kinematics(t, target, previous, engine_rad_s,
                         engine_rad_s / (t.gear_ratios.at(previous - 1) * t.final_drives.at(previous - 1))); // (D1)
}

ShiftKinematics road_kinematics(const Transmission& t, int target, int previous, double engine_rad_s,
                                double differential_rad_s) {
  ShiftKinematics k;
  k.target = target;
  k.previous = previous;
  k.engine_rad_s = engine_rad_s;
  k.differential_rad_s = differential_rad_s;
  k.output_rad_s = k.differential_rad_s * t.final_drives.at(target - 1); // (D2)
  k.sync_shaft_rad_s = t.gear_ratios.at(target - 1) * k.output_rad_s; // (D4)
  return k;
}

// The torque balance of the idle input shaft (D6), referred to the target gear (D7).
DragBreakdown gear_drag(const Transmission& t, const Oil& oil, const DragComponents& on, const ShiftKinematics& k,
                        double w_s, double oil_temperature_k) {
  const OilState s = oil_state(oil, oil_temperature_k);
  const int half = t.shaft_of(k.target);
  const double w_e = k.engine_rad_s;
  const double relative = w_e - w_s;           // the active shaft and both drums turn at w_e
  const double sg_rel = drag::smooth_sign(relative);
  const double sg_abs = drag::smooth_sign(w_s);
  const double i_k = t.gear_ratios.at(k.target - 1);
  DragBreakdown b;
  b.film_temperature_k = oil_temperature_k;
  // Relative drag: pulls the idle shaft towards engine speed.
  if (on.clutch) {
    const ClutchPack& pack = half == 1 ? t.clutch1 : t.clutch2;
    const drag::ClutchDrag c = drag::clutch_pack_torque_nm(pack, oil, oil_temperature_k, w_s, w_e);
    b.clutch = sg_rel * c.torque_nm;
    b.film_temperature_k = c.film_temperature_k;
  }
  if (on.couette)
    b.couette = sg_rel * drag::couette_torque_nm(t.couette_inner_radius_m, t.couette_outer_radius_m, t.couette_length_m,
                                                 s.dynamic_viscosity_pa_s, s.kinematic_viscosity_m2_s, relative);
  if (on.bearings) {
    for (double dm : t.intershaft_needle_dm_m)
      b.intershaft_needles += sg_rel * drag::bearing_torque_nm(t.needle_f0, dm, s.kinematic_viscosity_m2_s, relative);
    // Absolute drag: the idle shaft's own supports.
    for (double dm : half == 1 ? t.inner_shaft_support_dm_m : t.outer_shaft_support_dm_m)
      b.support_bearings -= sg_abs * drag::bearing_torque_nm(t.support_f0, dm, s.kinematic_viscosity_m2_s, w_s);
  }
  // The idlers of the idle half turn at w_s / i_m (D5); losses on them are referred to the shaft by / i_m.
  for (int m = 1; m <= t.gear_count(); ++m) {
    if (t.shaft_of(m) != half) continue;
    const double i_m = t.gear_ratios[m - 1];
    const double w_m = w_s / i_m;
    if (on.bearings) {
      const double rel = w_m - k.differential_rad_s * t.final_drives[m - 1];
      b.idler_needles -= drag::smooth_sign(rel) *
                         drag::bearing_torque_nm(t.needle_f0, t.idler_needle_dm_m, s.kinematic_viscosity_m2_s, rel) / i_m;
    }
    if (on.churning && t.idler_dipped[m - 1] > 0.5)
      b.churning -= sg_abs * drag::churning_torque_nm(t.idler_pitch_radius_m[m - 1], t.churning_face_width_m,
                                                      t.churning_immersion_m, t.sump_volume_m3, s.density_kg_m3,
                                                      s.kinematic_viscosity_m2_s, w_m) / i_m;
    if (on.windage)
      b.windage -= sg_abs * drag::windage_torque_nm(t.idler_pitch_radius_m[m - 1], t.windage_multiplier,
                                                    t.windage_gas_density_kg_m3, t.windage_gas_viscosity_m2_s, w_m) / i_m;
  }
  // T_D = i_k T_shaft (D7).
  b.clutch *= i_k, b.couette *= i_k, b.support_bearings *= i_k, b.intershaft_needles *= i_k;
  b.idler_needles *= i_k, b.churning *= i_k, b.windage *= i_k;
  return b;
}

double idle_shaft_speed_rad_s(const Transmission& t, const Oil& oil, const DragComponents& on, const ShiftKinematics& k,
                              double oil_temperature_k) {
  auto shaft_drag = [&](double w) { return gear_drag(t, oil, on, k, w, oil_temperature_k).total(); };
  double lo = 0.0, hi = 2.0 * k.engine_rad_s;
  double f_lo = shaft_drag(lo);
  const double f_hi = shaft_drag(hi);
  if ((f_lo > 0) == (f_hi > 0)) return kNotGiven;
  for (int i = 0; i < 80 && hi - lo > 1e-7 * k.engine_rad_s; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double f = shaft_drag(mid);
    if ((f > 0) == (f_lo > 0)) lo = mid, f_lo = f;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

// I_FW,k (D21): the idle half and its idlers referred to the target gear.
double reflected_inertia_kgm2(const Transmission& t, int gear) {
  const int half = t.shaft_of(gear);
  const double i_k = t.gear_ratios.at(gear - 1);
  double shaft = half == 1 ? t.inner_shaft_inertia_kgm2 + t.clutch1.hub_inertia_kgm2
                           : t.outer_shaft_inertia_kgm2 + t.clutch2.hub_inertia_kgm2;
  double idlers = 0;
  for (int m = 1; m <= t.gear_count(); ++m) {
    if (t.shaft_of(m) != half) continue;
    shaft += t.pinion_inertia_kgm2;
    const double ratio = i_k / t.gear_ratios[m - 1];
    idlers += t.idler_inertia_kgm2[m - 1] * ratio * ratio;
  }
  return i_k * i_k * shaft + idlers;
}

double reflected_inertia_kgm2(const Case& c) {
  return c.gear.reflected_inertia_kgm2 ? *c.gear.reflected_inertia_kgm2 : reflected_inertia_kgm2(c.transmission, c.gear.number);
}

} // namespace syncopt::model
