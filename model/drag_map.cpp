#include "syncopt/model/drag_map.hpp"

#include <algorithm>
#include <cmath>

namespace syncopt::model {

std::vector<int> previous_gears(const Transmission& t, int gear) {
  std::vector<int> out;
  for (int p : {gear - 1, gear + 1})
    if (p >= 1 && p <= t.gear_count() && t.shaft_of(p) != t.shaft_of(gear)) out.push_back(p);
  return out;
}

DragMapPoint drag_map_point(const Case& c, int previous, double w_e, double temperature_k) {
  return drag_path_point(c, shift_kinematics(c.transmission, c.gear.number, previous, w_e), temperature_k);
}

DragMapPoint drag_path_point(const Case& c, const ShiftKinematics& k, double temperature_k) {
  const Transmission& t = c.transmission;
  DragMapPoint p;
  p.gear = c.gear.number;
  p.previous_gear = k.previous;
  p.upshift = k.previous < c.gear.number;
  p.engine_rad_s = k.engine_rad_s;
  p.oil_temperature_k = temperature_k;
  p.idle_shaft_rad_s = idle_shaft_speed_rad_s(t, c.oil, c.drag.components, k, temperature_k);
  if (!given(p.idle_shaft_rad_s)) {
    p.valid = false;
    return p;
  }
  p.initial_slip_rad_s = k.slip_of(t, p.idle_shaft_rad_s);
  const double s = p.initial_slip_rad_s < 0 ? -1.0 : 1.0;
  auto opposing = [&](double w_s, DragBreakdown* b) {
    *b = gear_drag(t, c.oil, c.drag.components, k, w_s, temperature_k);
    return s * b->total();
  };
  // Sample the path, then refine the best sample by golden section on its bracket: in cold oil
  // the peak lies inside the path, not at its end (drag.md 1.2).
  constexpr int kSamples = 40;
  const double a = p.idle_shaft_rad_s, z = k.sync_shaft_rad_s;
  DragBreakdown b;
  int best = 0;
  double best_value = -1e300;
  for (int i = 0; i <= kSamples; ++i) {
    const double v = opposing(a + (z - a) * i / kSamples, &b);
    if (i == kSamples) p.end_opposing_nm = v;
    if (v > best_value) best_value = v, best = i;
  }
  double lo = a + (z - a) * std::max(best - 1, 0) / kSamples;
  double hi = a + (z - a) * std::min(best + 1, kSamples) / kSamples;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  DragBreakdown b1, b2;
  double f1 = opposing(x1, &b1), f2 = opposing(x2, &b2);
  for (int i = 0; i < 30; ++i) {
    if (f1 > f2) hi = x2, x2 = x1, f2 = f1, b2 = b1, x1 = hi - g * (hi - lo), f1 = opposing(x1, &b1);
    else lo = x1, x1 = x2, f1 = f2, b1 = b2, x2 = lo + g * (hi - lo), f2 = opposing(x2, &b2);
  }
  double peak_shaft = f1 > f2 ? x1 : x2;
  double peak = std::max(f1, f2);
  DragBreakdown peak_breakdown = f1 > f2 ? b1 : b2;
  const double sampled_shaft = a + (z - a) * best / kSamples;
  if (best_value > peak) { // the refinement never loses the best sample (an end of the path)
    peak = opposing(sampled_shaft, &peak_breakdown);
    peak_shaft = sampled_shaft;
  }
  p.peak_opposing_nm = peak;
  p.peak_slip_rad_s = k.slip_of(t, peak_shaft);
  p.breakdown = peak_breakdown;
  p.pi_d = peak / (c.actuator.design_force_n() * c.cone.mean_radius_m);
  return p;
}

std::vector<DragMapPoint> drag_map(const Case& c, const std::vector<double>& temperatures_k, int speed_count) {
  std::vector<DragMapPoint> out;
  const Transmission& t = c.transmission;
  for (double temperature : temperatures_k)
    for (int previous : previous_gears(t, c.gear.number))
      for (int i = 0; i < speed_count; ++i) {
        const double w_e = t.idle_engine_speed_rad_s +
                           (t.max_engine_speed_rad_s - t.idle_engine_speed_rad_s) * i / std::max(speed_count - 1, 1);
        out.push_back(drag_map_point(c, previous, w_e, temperature));
      }
  return out;
}

} // namespace syncopt::model
