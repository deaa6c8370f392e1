// The friction bodies' temperatures (docs/model.md section 18, (M54)-(M56)) against their closed
// forms: a train of equal pulses into a cooled lumped body reaches the geometric series' steady
// state; a constant flux's flash rise is the semi-infinite body's 2 q sqrt(t / pi) / e; the heat's
// depth in brass over a shift.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "syncopt/life/ring_temperature.hpp"

namespace syncopt {
namespace {

// A brass ring of about 0.4 kg (m c = 150 J/K) cooled by h A = 2 W/K: tau = 75 s. Pulses of 500 J
// every 10 s: r = exp(-10 / 75) = 0.875173; after five pulses the excess is
// (500 / 150)(1 - r^5) / (1 - r) = 12.99356 K, and the steady peak (500 / 150) / (1 - r) = 26.70369 K.
TEST(RingTemperature, EqualPulsesReachTheGeometricSeriesSteadyState) {
  const life::LumpedBody ring{150, 2};
  EXPECT_DOUBLE_EQ(ring.time_constant_s(), 75);
  std::vector<double> times, heats;
  for (int k = 0; k < 2000; ++k) times.push_back(10.0 * k), heats.push_back(500);
  const std::vector<double> bulk = life::bulk_after_pulses(ring, 313.15, times, heats);
  ASSERT_EQ(bulk.size(), 2000u);
  EXPECT_NEAR(bulk[0] - 313.15, 500.0 / 150, 1e-12) << "the first pulse on the oil's temperature";
  EXPECT_NEAR(bulk[4] - 313.15, 12.99356, 1e-5);
  const double peak = life::periodic_peak_k(ring, 313.15, 500, 10);
  EXPECT_NEAR(peak - 313.15, 26.70369, 1e-5);
  EXPECT_NEAR(bulk.back(), peak, 1e-9) << "the series has converged";
  for (std::size_t k = 1; k < bulk.size(); ++k) EXPECT_GE(bulk[k], bulk[k - 1] - 1e-12) << "a train only heats";
  // A longer interval: a lower peak.
  EXPECT_LT(life::periodic_peak_k(ring, 313.15, 500, 30), peak);
}

// Brass (k 109 W/(m K), rho 8530 kg/m^3, c 380 J/(kg K)): e = sqrt(k rho c) = 18,796.6 W s^0.5/(m^2 K).
// A constant 1 MW/m^2 for 0.2 s: dT = 2 q sqrt(t / pi) / e = 26.8467 K, the same whether the flux is
// given as one interval or ten (superposition telescopes). A flux falling linearly to zero over
// the same shift, half the energy, rises less and peaks before its end.
TEST(RingTemperature, AConstantFluxsFlashRiseIsTheSemiInfiniteFormula) {
  const double e = std::sqrt(109.0 * 8530 * 380);
  EXPECT_NEAR(e, 18796.6, 0.1);
  const std::vector<double> one = life::flash_rise_k({0, 0.2}, {1e6}, e);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_NEAR(one[0], 26.8467, 1e-4);
  EXPECT_NEAR(one[0], 2 * 1e6 * std::sqrt(0.2 / M_PI) / e, 1e-12);
  std::vector<double> times, flux;
  for (int i = 0; i <= 10; ++i) times.push_back(0.02 * i);
  flux.assign(10, 1e6);
  const std::vector<double> ten = life::flash_rise_k(times, flux, e);
  EXPECT_NEAR(ten.back(), one[0], 1e-9);
  for (std::size_t i = 0; i < ten.size(); ++i) EXPECT_NEAR(ten[i], 2 * 1e6 * std::sqrt(times[i + 1] / M_PI) / e, 1e-9);
  std::vector<double> falling;
  for (int i = 0; i < 10; ++i) falling.push_back(1e6 * (1 - (i + 0.5) / 10));
  const std::vector<double> f = life::flash_rise_k(times, falling, e);
  double peak = 0;
  std::size_t at = 0;
  for (std::size_t i = 0; i < f.size(); ++i)
    if (f[i] > peak) peak = f[i], at = i;
  EXPECT_LT(peak, one[0]);
  EXPECT_LT(at, f.size() - 1) << "a falling flux's surface cools before the shift ends";
}

// kappa = k / (rho c) = 3.3627e-5 m^2/s: sqrt(kappa t) is 1.834 mm at 0.1 s and 3.176 mm at 0.3 s,
// about a ring's wall: the semi-infinite estimate stops holding within a long shift.
TEST(RingTemperature, TheHeatsDepthInBrassOverAShift) {
  const double kappa = 109.0 / (8530 * 380);
  EXPECT_NEAR(life::penetration_depth_m(kappa, 0.1) * 1e3, 1.834, 1e-3);
  EXPECT_NEAR(life::penetration_depth_m(kappa, 0.3) * 1e3, 3.176, 1e-3);
}

// A flux falling linearly from 2 q to 0 over t_s (M61), by hand: its flash peaks at t_s / 2 at
// 2 q / (e sqrt(pi)) (2 sqrt(t_s / 2) - 4/3 (t_s / 2)^1.5 / t_s) = (8/3) q sqrt(t_s / 2) / (e sqrt(pi)),
// 2 sqrt(2) / 3 = 0.9428 of a constant flux's rise with the same energy and time.
TEST(RingTemperature, AFallingFluxsFlashPeakIsDuhamelsSumOfItsPieces) {
  const double q = 1e6, t_s = 0.2, e = 18796.6;
  const double by_hand = 8.0 / 3.0 * q * std::sqrt(t_s / 2) / (e * std::sqrt(M_PI));
  EXPECT_NEAR(life::falling_flux_flash_peak_k(q, t_s, e), by_hand, 1e-12 * by_hand);
  EXPECT_NEAR(by_hand / (2 * q * std::sqrt(t_s / M_PI) / e), 2 * std::sqrt(2.0) / 3, 1e-12);
  // (M56)'s piecewise-constant sum over 4,000 steps of the same falling flux peaks there too.
  const int n = 4000;
  std::vector<double> times, flux;
  for (int i = 0; i <= n; ++i) times.push_back(t_s * i / n);
  for (int i = 0; i < n; ++i) flux.push_back(2 * q * (1 - (i + 0.5) / n));
  const std::vector<double> rise = life::flash_rise_k(times, flux, e);
  const auto peak = std::max_element(rise.begin(), rise.end());
  EXPECT_NEAR(*peak, by_hand, 1e-4 * by_hand);
  EXPECT_NEAR(times[static_cast<std::size_t>(peak - rise.begin()) + 1], t_s / 2, 2 * t_s / n);
}

// C = 150 J/K, G = 2 W/K (tau = 75 s), Q = 500 J per shift, a 10 K flash, the oil at 40 degC and a
// 20 K rise allowed: shift k finds the bulk (Q/C) r (1 - r^(k-1)) / (1 - r) over the oil,
// r = exp(-dt / tau), and peaks max(Q/C, 10 K) above that. Every 10 s (r = 0.875173) the sixth
// shift is the first past the limit ((k - 1) > ln(0.57211) / ln(r) = 4.19); every 60 s the
// bulk never exceeds (10/3) r / (1 - r) = 2.72 K and the burst passes.
TEST(RingTemperature, ABurstPassesItsLimitAtTheHandShift) {
  const life::LumpedBody ring{150, 2};
  const double oil = 313.15, limit = oil + 20;
  const life::BurstTemperatures hot = life::burst_temperatures(ring, oil, 30, 10, 500, 10, limit);
  ASSERT_EQ(hot.shifts.size(), 30u);
  ASSERT_TRUE(hot.first_over);
  EXPECT_EQ(*hot.first_over, 6);
  const double r = std::exp(-10.0 / 75);
  for (int k = 1; k <= 30; ++k) {
    const life::BurstShift& s = hot.shifts[static_cast<std::size_t>(k - 1)];
    const double before = oil + 500.0 / 150 * r * (1 - std::pow(r, k - 1)) / (1 - r);
    EXPECT_NEAR(s.bulk_before_k, before, 1e-9) << k;
    EXPECT_NEAR(s.peak_k, before + 10, 1e-9) << k;
    EXPECT_EQ(s.peak_k > limit, k >= 6) << k;
  }
  EXPECT_DOUBLE_EQ(hot.peak_k, hot.shifts.back().peak_k);
  const life::BurstTemperatures spaced = life::burst_temperatures(ring, oil, 30, 60, 500, 10, limit);
  EXPECT_FALSE(spaced.first_over);
  EXPECT_LT(spaced.peak_k - oil, 10 + 500.0 / 150 * std::exp(-0.8) / (1 - std::exp(-0.8)) + 1e-9);
  // Without a flash the shift's own heat is its peak over the bulk it found.
  EXPECT_NEAR(life::burst_temperatures(ring, oil, 1, 10, 500, 0, limit).peak_k, oil + 500.0 / 150, 1e-12);
}

TEST(RingTemperature, BadInputIsACallersBug) {
  const life::LumpedBody ring{150, 2};
  EXPECT_THROW(life::bulk_after_pulses(ring, 300, {0, 1}, {1}), std::invalid_argument);
  EXPECT_THROW(life::bulk_after_pulses(ring, 300, {1, 1}, {1, 1}), std::invalid_argument);
  EXPECT_THROW(life::bulk_after_pulses({0, 2}, 300, {0}, {1}), std::invalid_argument);
  EXPECT_THROW(life::flash_rise_k({0, 1}, {1, 2}, 1e4), std::invalid_argument);
  EXPECT_THROW(life::flash_rise_k({0, 0}, {1}, 1e4), std::invalid_argument);
  EXPECT_THROW(life::flash_rise_k({0, 1}, {1}, 0), std::invalid_argument);
  EXPECT_THROW(life::periodic_peak_k(ring, 300, 1, 0), std::invalid_argument);
}

} // namespace
} // namespace syncopt
