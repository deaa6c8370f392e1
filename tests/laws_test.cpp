// The force and torque laws evaluated by hand (model.md sections 2-4, 7; paper eqs 5, 25).

#include <gtest/gtest.h>

#include <cmath>

#include "syncopt/model/synchroniser_laws.hpp"

namespace syncopt::model::laws {
namespace {

constexpr double kDeg = kPi / 180.0;

TEST(Laws, DimensionlessConeTorqueOfTable1) {
  Cone c;
  c.angle_rad = 7 * kDeg;
  c.friction_dynamic = 0.1;
  c.count = 1;
  EXPECT_NEAR(pi_cone(c), 0.1 / std::sin(7 * kDeg), 1e-15);
  EXPECT_NEAR(pi_cone(c), 0.8206, 5e-5); // issue 5's hand value
  c.count = 2;
  EXPECT_NEAR(pi_cone(c), 2 * 0.8206, 1e-4);
}

TEST(Laws, DimensionlessIndexingTorqueAtRatio1p2) {
  Chamfer ch;
  ch.angle_rad = 60 * kDeg;
  ch.friction = 0.1;
  ch.pitch_radius_m = 0.060;
  Cone c;
  c.mean_radius_m = 0.050;
  EXPECT_NEAR(pi_index(ch, c), 0.5416, 5e-5); // (1 - 0.1 tan 60)/(0.1 + tan 60) x 1.2
}

TEST(Laws, BackwardChamferFactorIsPositive) {
  // model.md section 4: backward (1 + mu tan b)/(tan b - mu) > 0; the paper's eq 6 gives -0.72.
  const double b = 60 * kDeg;
  // By hand: (1 + 0.1 x 1.7320508) / (1.7320508 - 0.1) = 0.718853; 1 / tan 60 deg = 0.577350.
  EXPECT_NEAR(chamfer_factor(b, -0.1), 0.718853, 1e-6);
  EXPECT_GT(chamfer_factor(b, -0.1), 0.0);
  EXPECT_NEAR(chamfer_factor(b, 0.0), 0.577350, 1e-6);
}

TEST(Laws, OrificeFlowOfTheDefaultActuator) {
  // C_D pi D^2/4 sqrt(2 dP / rho): 0.61 x 1.131e-6 m^2 x sqrt(2 x 1e6 / 836.19) = 3.374e-5 m^3/s.
  const double q = orifice_flow_m3_s(0.61, 1.2e-3, 1e6, 836.1875);
  EXPECT_NEAR(q, 3.3740e-5, 5e-9); // the hand value above, to its digits
  EXPECT_NEAR(orifice_flow_m3_s(0.61, 1.2e-3, -1e6, 836.1875), -q, 1e-20); // odd in dP
  EXPECT_EQ(orifice_flow_m3_s(0.61, 1.2e-3, 0, 836.1875), 0.0);
}

TEST(Laws, CavitationSoftensOnlyAnEmptyingChamber) {
  EXPECT_EQ(effective_bulk_modulus_pa(1e9, -0.1e6, +1e-6), 1e9); // refilling from the floor
  EXPECT_EQ(effective_bulk_modulus_pa(1e9, -0.1e6, -1e-6), 0.0); // at the floor, emptying
  EXPECT_NEAR(effective_bulk_modulus_pa(1e9, 0.0, -1e-6), 1e9 * (1 - std::exp(-10.0)), 1.0);
}

TEST(Laws, DetentFallsLinearlyToZero) {
  Detent d{50.0, 1e-3};
  EXPECT_DOUBLE_EQ(detent_force_n(d, 0), 50.0);
  EXPECT_DOUBLE_EQ(detent_force_n(d, 0.5e-3), 25.0);
  EXPECT_DOUBLE_EQ(detent_force_n(d, 2e-3), 0.0);
}

TEST(Laws, SqueezeFilmAtContactOfTheDefaultCone) {
  Cone c;
  c.angle_rad = 7 * kDeg;
  c.mean_radius_m = 0.0475;
  c.land_semi_width_m = 0.15e-3;
  c.land_count = 1;
  // 16 pi x 0.02927 x 0.0475 x (0.15e-3)^3 x 0.1 x sin^2(7 deg) / (10e-6)^3 = 0.3503 N at 0.1 m/s.
  EXPECT_NEAR(squeeze_film_force_n(c, 0.029266, 0.1, 10e-6), 0.3503, 5e-4);
}

TEST(Laws, AnalyticTimesOfTheDefaultCase) {
  // eq 23: 82.1 x 0.0097 / (13.78 - 2) = 67.6 ms; eq 24: sqrt(2 x 0.05 x 0.00973 / (9.57 - 2)) = 11.34 ms.
  EXPECT_NEAR(analytic_sync_time_s(-82.1, 0.0097, 13.78, -2.0), 67.60e-3, 0.01e-3);
  EXPECT_NEAR(analytic_unblock_time_s(0.05, 0.00973, 9.57, 2.0), 11.34e-3, 0.01e-3);
}

} // namespace
} // namespace syncopt::model::laws
