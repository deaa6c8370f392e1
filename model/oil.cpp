#include "syncopt/model/oil.hpp"

#include <algorithm>
#include <cmath>

namespace syncopt::model {
namespace {
constexpr double kWaltherOffsetCst = 0.7; // ASTM D341, valid for nu >= 2 cSt
double loglog(double nu_m2_s) { return std::log10(std::log10(nu_m2_s * 1e6 + kWaltherOffsetCst)); }
} // namespace

// drag.md (D8)
WaltherFit walther_fit(double nu1_m2_s, double t1_k, double nu2_m2_s, double t2_k) {
  WaltherFit fit;
  fit.b = (loglog(nu1_m2_s) - loglog(nu2_m2_s)) / (std::log10(t2_k) - std::log10(t1_k));
  fit.a = loglog(nu1_m2_s) + fit.b * std::log10(t1_k);
  return fit;
}

// drag.md (D8)
double walther_kinematic_viscosity_m2_s(const WaltherFit& fit, double temperature_k) {
  // 10^x as exp(x ln 10): the same function, a third of pow's cost (the drag map calls this in
  // every film-heating iteration).
  constexpr double kLn10 = 2.302585092994045684;
  const double nu_cst = std::exp(kLn10 * std::exp(kLn10 * (fit.a - fit.b * std::log10(temperature_k)))) - kWaltherOffsetCst;
  return nu_cst * 1e-6;
}

VogelFit vogel_fit(const double t[3], const double nu[3]) {
  // ln nu = ln a + b / (T - c): the ratio of differences fixes c, found by bisection below min T.
  const double l0 = std::log(nu[0]), l1 = std::log(nu[1]), l2 = std::log(nu[2]);
  const double target = (l0 - l1) / (l1 - l2);
  auto ratio = [&](double c) {
    return (1.0 / (t[0] - c) - 1.0 / (t[1] - c)) / (1.0 / (t[1] - c) - 1.0 / (t[2] - c));
  };
  const double t_min = std::min({t[0], t[1], t[2]});
  double lo = 0.0, hi = t_min - 1e-6;
  const double f_lo = ratio(lo) - target;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if ((ratio(mid) - target > 0) == (f_lo > 0)) lo = mid;
    else hi = mid;
  }
  VogelFit fit;
  fit.c_k = 0.5 * (lo + hi);
  fit.b = (l0 - l1) / (1.0 / (t[0] - fit.c_k) - 1.0 / (t[1] - fit.c_k));
  fit.ln_a = l0 - fit.b / (t[0] - fit.c_k);
  return fit;
}

double vogel_kinematic_viscosity_m2_s(const VogelFit& fit, double temperature_k) {
  return std::exp(fit.ln_a + fit.b / (temperature_k - fit.c_k));
}

namespace {

// The fits depend on the oil's data points alone, but oil_state() is called thousands of times
// per drag table (the clutch's film heating iterates on temperature): the last fit of each
// thread is kept (the Vogel fit is a 200-step bisection). Same arithmetic, same bits.
struct FitCache {
  double key[4] = {kNotGiven, kNotGiven, kNotGiven, kNotGiven};
  VogelFit vogel;
  WaltherFit walther;
  bool holds(const double k[4]) const { return std::equal(k, k + 4, key); }
};

} // namespace

// drag.md (D8), (D9)
OilState oil_state(const Oil& oil, double temperature_k) {
  OilState s;
  thread_local FitCache cache;
  if (oil.cold_point_k && oil.kinematic_viscosity_cold_m2_s) {
    const double key[4] = {oil.kinematic_viscosity_100c_m2_s, oil.kinematic_viscosity_40c_m2_s,
                           *oil.kinematic_viscosity_cold_m2_s, *oil.cold_point_k};
    if (!cache.holds(key)) {
      const double t[3] = {100.0 + kCelsiusToKelvin, 40.0 + kCelsiusToKelvin, *oil.cold_point_k};
      const double nu[3] = {key[0], key[1], key[2]};
      cache = FitCache{{key[0], key[1], key[2], key[3]}, vogel_fit(t, nu), {}};
    }
    s.kinematic_viscosity_m2_s = vogel_kinematic_viscosity_m2_s(cache.vogel, temperature_k);
  } else {
    const double key[4] = {oil.kinematic_viscosity_40c_m2_s, oil.kinematic_viscosity_100c_m2_s, -1.0, -1.0};
    if (!cache.holds(key))
      cache = FitCache{{key[0], key[1], key[2], key[3]}, {},
                       walther_fit(key[0], 40.0 + kCelsiusToKelvin, key[1], 100.0 + kCelsiusToKelvin)};
    s.kinematic_viscosity_m2_s = walther_kinematic_viscosity_m2_s(cache.walther, temperature_k);
  }
  s.temperature_k = temperature_k;
  s.density_kg_m3 = oil.density_15c_kg_m3 *
                    (1.0 - oil.density_coefficient_per_k * (temperature_k - (15.0 + kCelsiusToKelvin)));
  s.dynamic_viscosity_pa_s = s.density_kg_m3 * s.kinematic_viscosity_m2_s;
  return s;
}

} // namespace syncopt::model
