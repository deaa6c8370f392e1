#include "syncopt/life/ring_temperature.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace syncopt::life {

std::vector<double> bulk_after_pulses(const LumpedBody& body, double oil_k, const std::vector<double>& times_s, const std::vector<double>& heats_j) {
  if (times_s.size() != heats_j.size()) throw std::invalid_argument("bulk_after_pulses: one heat per time");
  if (!(body.heat_capacity_j_k > 0) || !(body.conductance_w_k > 0)) throw std::invalid_argument("bulk_after_pulses: a body needs capacity and conductance");
  std::vector<double> out;
  out.reserve(times_s.size());
  double excess_k = 0; // over the oil, just after the previous pulse
  for (std::size_t k = 0; k < times_s.size(); ++k) {
    if (k > 0) {
      const double gap = times_s[k] - times_s[k - 1];
      if (!(gap > 0)) throw std::invalid_argument("bulk_after_pulses: the times must increase");
      excess_k *= std::exp(-gap / body.time_constant_s()); // cooled to the oil between shifts
    }
    excess_k += heats_j[k] / body.heat_capacity_j_k; // a shift is short against tau: its heat arrives at once
    out.push_back(oil_k + excess_k);
  }
  return out;
}

double periodic_peak_k(const LumpedBody& body, double oil_k, double heat_j, double interval_s) {
  if (!(interval_s > 0)) throw std::invalid_argument("periodic_peak_k: the interval must be positive");
  return oil_k + heat_j / body.heat_capacity_j_k / (1 - std::exp(-interval_s / body.time_constant_s()));
}

std::vector<double> flash_rise_k(const std::vector<double>& times_s, const std::vector<double>& flux_w_m2, double effusivity) {
  if (times_s.size() != flux_w_m2.size() + 1) throw std::invalid_argument("flash_rise_k: the times are the intervals' ends, one more than the fluxes");
  if (!(effusivity > 0)) throw std::invalid_argument("flash_rise_k: the effusivity must be positive");
  std::vector<double> out;
  for (std::size_t n = 1; n < times_s.size(); ++n) {
    const double t = times_s[n];
    double sum = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!(times_s[i + 1] > times_s[i])) throw std::invalid_argument("flash_rise_k: the times must increase");
      sum += flux_w_m2[i] * (std::sqrt(t - times_s[i]) - std::sqrt(std::max(t - times_s[i + 1], 0.0)));
    }
    out.push_back(2 / std::sqrt(M_PI) / effusivity * sum);
  }
  return out;
}

double penetration_depth_m(double diffusivity_m2_s, double duration_s) { return std::sqrt(diffusivity_m2_s * duration_s); }

double falling_flux_flash_peak_k(double mean_flux_w_m2, double duration_s, double effusivity) {
  if (!(effusivity > 0) || !(duration_s > 0)) throw std::invalid_argument("falling_flux_flash_peak_k: the effusivity and the duration must be positive");
  const double t = duration_s / 2; // d/dt (2 sqrt(t) - 4/3 t^1.5 / t_s) = 0
  return 2 * mean_flux_w_m2 / (effusivity * std::sqrt(M_PI)) * (2 * std::sqrt(t) - 4.0 / 3.0 * t * std::sqrt(t) / duration_s);
}

BurstTemperatures burst_temperatures(const LumpedBody& body, double oil_k, int shifts, double interval_s, double heat_j, double flash_k,
                                     double limit_k) {
  if (shifts < 1 || !(interval_s > 0)) throw std::invalid_argument("burst_temperatures: a burst needs a shift and a positive interval");
  std::vector<double> times, heats;
  for (int k = 0; k < shifts; ++k) {
    times.push_back(k * interval_s);
    heats.push_back(heat_j);
  }
  const std::vector<double> after = bulk_after_pulses(body, oil_k, times, heats);
  BurstTemperatures out;
  for (int k = 0; k < shifts; ++k) {
    BurstShift s;
    s.bulk_after_k = after[static_cast<std::size_t>(k)];
    s.bulk_before_k = s.bulk_after_k - heat_j / body.heat_capacity_j_k;
    s.peak_k = std::max(s.bulk_after_k, s.bulk_before_k + flash_k);
    if (!out.first_over && s.peak_k > limit_k) out.first_over = k + 1;
    out.peak_k = std::max(out.peak_k, s.peak_k);
    out.shifts.push_back(s);
  }
  return out;
}

} // namespace syncopt::life
