#include "syncopt/duty/preselection.hpp"

#include <algorithm>
#include <cstddef>
#include <map>

#include "syncopt/model/parameters.hpp"

namespace syncopt::duty {

int EngagementCount::count(int gear, Direction direction) const {
  return static_cast<int>(std::count_if(engagements.begin(), engagements.end(),
                                        [&](const SynchroniserEngagement& e) { return e.gear == gear && e.direction == direction; }));
}

EngagementCount count_engagements(const GearTrace& trace, const std::vector<int>& gear_shaft, const PreselectionRule& rule) {
  EngagementCount out;
  const std::size_t n = trace.time_s.size();
  if (n == 0 || gear_shaft.empty()) return out;
  const int gears = static_cast<int>(gear_shaft.size());
  auto shaft = [&](int g) { return g >= 1 && g <= gears ? gear_shaft[static_cast<std::size_t>(g - 1)] : 0; };
  // The gear whose synchroniser is engaged on each input shaft (0: none; it stays engaged while
  // its clutch is open, in neutral too).
  std::map<int, int> on_shaft;
  auto engage = [&](std::size_t k, int gear, int engaged, Trigger trigger) {
    SynchroniserEngagement e;
    e.time_s = trace.time_s[k];
    e.gear = gear;
    e.engaged_gear = engaged;
    e.released_gear = on_shaft[shaft(gear)];
    e.direction = gear > engaged ? Direction::Up : Direction::Down; // from neutral: up
    e.trigger = trigger;
    e.vehicle_speed_m_s = trace.vehicle_speed_m_s[k];
    e.engine_speed_rad_s = trace.engine_speed_rad_s ? (*trace.engine_speed_rad_s)[k] : model::kNotGiven;
    e.oil_temperature_k = trace.oil_temperature_k ? (*trace.oil_temperature_k)[k] : model::kNotGiven;
    out.engagements.push_back(e);
  };
  // The gear driving (0: neutral, the clutches open), and the intent, up at first: a cycle
  // starts at rest, and the next move is away from it.
  int driving = 0;
  bool up = true;
  for (std::size_t k = 0; k < n; ++k) {
    // The intent from the vehicle's acceleration (central differences, one-sided at the ends).
    const std::size_t a = k == 0 ? 0 : k - 1, b = k + 1 < n ? k + 1 : n - 1;
    if (b > a) {
      const double accel = (trace.vehicle_speed_m_s[b] - trace.vehicle_speed_m_s[a]) / (trace.time_s[b] - trace.time_s[a]);
      if (accel > rule.accelerating_m_s2) up = true;
      else if (accel < -rule.decelerating_m_s2) up = false;
    }
    // The driver's shift: a clutch swap where its gear is engaged already, else its synchroniser.
    const int g = trace.gear[k];
    if (g != driving) {
      ++out.driver_shifts;
      if (g != 0 && on_shaft[shaft(g)] != g) {
        engage(k, g, driving, Trigger::Shift);
        on_shaft[shaft(g)] = g;
      }
      driving = g;
    }
    // The controller's preselection on the idle half; at rest in neutral, first gear.
    const int wanted = driving == 0 ? 1 : std::clamp(driving + (up ? 1 : -1), 1, gears);
    if (wanted != driving && (driving == 0 || shaft(wanted) != shaft(driving)) && on_shaft[shaft(wanted)] != wanted) {
      engage(k, wanted, driving, Trigger::Preselection);
      on_shaft[shaft(wanted)] = wanted;
    }
  }
  for (std::size_t k = 1; k < n; ++k)
    out.distance_m += 0.5 * (trace.vehicle_speed_m_s[k] + trace.vehicle_speed_m_s[k - 1]) * (trace.time_s[k] - trace.time_s[k - 1]);
  out.duration_s = trace.time_s.back() - trace.time_s.front();
  return out;
}

} // namespace syncopt::duty
