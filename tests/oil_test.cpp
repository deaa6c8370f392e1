// Oil properties against drag.md section 2.2 (Walther through nu40 35, nu100 7 cSt; rho15 850).

#include <gtest/gtest.h>

#include "syncopt/model/oil.hpp"

namespace syncopt::model {
namespace {

Oil default_oil() {
  Oil o;
  o.kinematic_viscosity_40c_m2_s = 35e-6;
  o.kinematic_viscosity_100c_m2_s = 7e-6;
  o.density_15c_kg_m3 = 850;
  o.density_coefficient_per_k = 6.5e-4;
  return o;
}

TEST(Oil, WaltherReproducesItsDefiningPointsExactly) {
  const Oil o = default_oil();
  EXPECT_NEAR(oil_state(o, 313.15).kinematic_viscosity_m2_s, 35e-6, 1e-15);
  EXPECT_NEAR(oil_state(o, 373.15).kinematic_viscosity_m2_s, 7e-6, 1e-15);
}

TEST(Oil, WaltherCoefficientsMatchDragSpec) {
  const WaltherFit f = walther_fit(35e-6, 313.15, 7e-6, 373.15);
  EXPECT_NEAR(f.a, 8.1704, 1e-4); // drag.md 2.2: A = 8.1704, B = 3.1972
  EXPECT_NEAR(f.b, 3.1972, 1e-4);
}

// drag.md table 2.2 (rounded to 3 significant figures there): 1 % tolerance.
TEST(Oil, ViscosityAndDensityTableWithinOnePercent) {
  struct Row { double t_c, nu_cst, rho; };
  const Row rows[] = {{80, 10.7, 814}, {20, 82.0, 847}, {0, 252, 858}, {-20, 1160, 869}, {-30, 3064, 875}, {-40, 9714, 880}};
  for (const Row& r : rows) {
    const OilState s = oil_state(default_oil(), r.t_c + kCelsiusToKelvin);
    EXPECT_NEAR(s.kinematic_viscosity_m2_s * 1e6, r.nu_cst, 0.01 * r.nu_cst) << r.t_c;
    EXPECT_NEAR(s.density_kg_m3, r.rho, 0.01 * r.rho) << r.t_c;
  }
}

TEST(Oil, VogelFitThroughThreePointsReproducesThem) {
  Oil o = default_oil();
  o.cold_point_k = -20 + kCelsiusToKelvin;
  o.kinematic_viscosity_cold_m2_s = 1000e-6; // a measured cold point below Walther's 1160 cSt
  EXPECT_NEAR(oil_state(o, 313.15).kinematic_viscosity_m2_s, 35e-6, 1e-6 * 35e-6);
  EXPECT_NEAR(oil_state(o, 373.15).kinematic_viscosity_m2_s, 7e-6, 1e-6 * 7e-6);
  EXPECT_NEAR(oil_state(o, 253.15).kinematic_viscosity_m2_s, 1000e-6, 1e-6 * 1000e-6);
  // Between its points it stays monotone, and below Walther's curve near the cold point.
  EXPECT_LT(oil_state(o, 263.15).kinematic_viscosity_m2_s, oil_state(default_oil(), 263.15).kinematic_viscosity_m2_s);
}

TEST(Oil, ColderOilIsMoreViscous) {
  double previous = 0;
  for (double t = 150; t >= -40; t -= 10) {
    const double mu = oil_state(default_oil(), t + kCelsiusToKelvin).dynamic_viscosity_pa_s;
    EXPECT_GT(mu, previous);
    previous = mu;
  }
}

} // namespace
} // namespace syncopt::model
