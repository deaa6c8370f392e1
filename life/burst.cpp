#include "syncopt/life/burst.hpp"

#include <cmath>
#include <stdexcept>

namespace syncopt::life {

bool burst_given(const model::Case& c) { return c.lining.given() && c.lining.hot_body_given() && c.lining.burst_shifts.has_value(); }

DesignShiftBurst design_shift_burst(const model::Case& c, const model::EngagementResult& design_shift) {
  if (!burst_given(c)) throw std::invalid_argument("design_shift_burst: the case's lining gives no hot body and burst");
  if (!model::given(design_shift.sync_time_s) || !(*design_shift.sync_time_s > 0))
    throw std::invalid_argument("design_shift_burst: the design shift did not synchronise");
  const model::Lining& l = c.lining;
  DesignShiftBurst out;
  out.shifts = static_cast<int>(std::lround(*l.burst_shifts));
  out.interval_s = *l.burst_interval_s;
  out.oil_k = c.oil.temperature_k;
  out.limit_k = *l.max_temperature_k;
  out.heat_j = *l.hot_body_heat_share * design_shift.friction_work_j;
  out.slip_time_s = *design_shift.sync_time_s;
  // Every surface takes 1/n_c of the work (one friction, (M51)); the body's face its share of it.
  const double face_m2 = 2 * M_PI * c.cone.mean_radius_m * c.cone.face_width_m;
  out.mean_flux_w_m2 = *l.hot_body_heat_share * design_shift.sync_friction_work_j / (c.cone.count * face_m2 * out.slip_time_s);
  if (l.hot_body_effusivity) out.flash_k = falling_flux_flash_peak_k(out.mean_flux_w_m2, out.slip_time_s, *l.hot_body_effusivity);
  const LumpedBody body{*l.hot_body_heat_capacity_j_k, *l.hot_body_conductance_w_k};
  out.temperatures = burst_temperatures(body, out.oil_k, out.shifts, out.interval_s, out.heat_j, out.flash_k, out.limit_k);
  return out;
}

} // namespace syncopt::life
