// The drag model (drag.md): each component against its published formula evaluated by hand and
// against drag.md's magnitudes, limiting cases, the DCT kinematics, the idle equilibrium, the
// reflected inertias and the 40 degC rows of drag.md table 8.5.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/model/dct_drag.hpp"
#include "syncopt/model/drag_components.hpp"
#include "syncopt/model/drag_map.hpp"
#include "syncopt/model/drag_torque.hpp"
#include "syncopt/model/engagement.hpp"
#include "syncopt/model/oil.hpp"
#include "syncopt/tests/support/run_cli.hpp"

namespace syncopt::model {
namespace {

constexpr double kRpm = 2 * kPi / 60;

Case dct_gear(int gear, const std::vector<std::string>& sets = {}) {
  return cases::load_case_file(test::bundled_case("dct6.toml"), sets).gear(gear);
}

OilState oil_at(double t_c) { return oil_state(dct_gear(4).oil, t_c + kCelsiusToKelvin); }

// ---- components against drag.md's magnitudes ------------------------------------------------

TEST(Bearings, PalmgrenRowsOfDragTable3p2) {
  // drag.md 3.2, rounded to two figures there: 5 % tolerance.
  struct Row { double t_c, ball, needle; };
  for (const Row& r : {Row{40, 0.096, 0.059}, Row{0, 0.36, 0.22}, Row{-20, 0.99, 0.60}, Row{-30, 1.90, 1.15}}) {
    const double nu = oil_at(r.t_c).kinematic_viscosity_m2_s;
    EXPECT_NEAR(drag::bearing_torque_nm(2, 0.060, nu, 3000 * kRpm), r.ball, 0.05 * r.ball) << r.t_c;
    EXPECT_NEAR(drag::bearing_torque_nm(6, 0.045, nu, 1000 * kRpm), r.needle, 0.05 * r.needle) << r.t_c;
  }
}

TEST(Bearings, HandEvaluatedPalmgren) {
  // 1e-7 x 2 x (35 cSt x 3000 rpm)^(2/3) x 60^3 N mm = 1e-7 x 2 x 2226.1 x 216000 = 96.17 N mm.
  EXPECT_NEAR(drag::bearing_torque_nm(2, 0.060, 35e-6, 3000 * kRpm), 1e-7 * 2 * std::pow(105000.0, 2.0 / 3) * 216000 * 1e-3, 1e-6);
  // Low-speed branch 160e-7 f0 dm^3 (nu n well below 2000 cSt rpm).
  EXPECT_NEAR(drag::bearing_torque_nm(2, 0.060, 35e-6, 1 * kRpm), 160e-7 * 2 * 216000 * 1e-3, 1e-3 * 160e-7 * 2 * 216);
}

TEST(Couette, RowsOfDragTable4p3) {
  // R1 16, R2 18.5, L 120 mm, 3000 rpm relative: 0.030 N m at 40 degC (Taylor cells), 0.49 at -20 (laminar).
  const OilState warm = oil_at(40), cold = oil_at(-20);
  EXPECT_NEAR(drag::couette_torque_nm(0.016, 0.0185, 0.12, warm.dynamic_viscosity_pa_s, warm.kinematic_viscosity_m2_s, 3000 * kRpm), 0.030, 0.0015);
  EXPECT_NEAR(drag::couette_torque_nm(0.016, 0.0185, 0.12, cold.dynamic_viscosity_pa_s, cold.kinematic_viscosity_m2_s, 3000 * kRpm), 0.49, 0.015);
}

TEST(Couette, LaminarBranchIsTheExactTaylorCouetteTorque) {
  const double w = 10.0, mu = 1.0, nu = 1e-3; // Re = 10 x 0.016 x 0.0025 / 1e-3 = 0.4: laminar
  const double exact = 4 * kPi * mu * 0.12 * w * 0.016 * 0.016 * 0.0185 * 0.0185 / (0.0185 * 0.0185 - 0.016 * 0.016);
  EXPECT_NEAR(drag::couette_torque_nm(0.016, 0.0185, 0.12, mu, nu, w), exact, 1e-12 * exact);
}

ClutchPack k2(double flow_l_min = 1.0) {
  ClutchPack p = dct_gear(4).transmission.clutch2;
  p.open_flow_m3_s = flow_l_min * 1e-3 / 60;
  p.film_heating = false;
  return p;
}

TEST(Clutch, FullFilmLimitWithAmpleFlow) {
  // Q far above Q_full: T = N k_g pi mu dw (ro^4 - ri^4) / (2h) (drag.md 5.1).
  const OilState s = oil_at(40);
  const double dw = 1000 * kRpm;
  const double expected = 10 * 0.75 * kPi * s.dynamic_viscosity_pa_s * dw * (std::pow(0.082, 4) - std::pow(0.062, 4)) / (2 * 0.2e-3);
  EXPECT_NEAR(drag::clutch_pack_torque_isothermal_nm(k2(1e4), s.dynamic_viscosity_pa_s, s.density_kg_m3, 0, dw, 0), expected, 1e-9 * expected);
  // drag.md 5.7: 0.73 N m per interface per 1000 rpm of slip (k_g = 1).
  EXPECT_NEAR(expected / (10 * 0.75), 0.73, 0.01);
}

TEST(Clutch, FlowLimitedMagnitudesOfDrag5p7) {
  // K2 at 40 degC with 0.1 L/min per interface; drag.md 5.7 gives two figures: 5 %.
  const OilState s = oil_at(40);
  struct Row { double drum_rpm, hub_rpm, torque; };
  for (const Row& r : {Row{1500, 2003, 0.34}, Row{3000, 4007, 0.45}, Row{3000, 1776, 0.65}, Row{6000, 8013, 0.78}, Row{3000, 0, 2.2}}) {
    const double t = drag::clutch_pack_torque_isothermal_nm(k2(), s.dynamic_viscosity_pa_s, s.density_kg_m3,
                                                            r.hub_rpm * kRpm, r.drum_rpm * kRpm, 0);
    EXPECT_NEAR(t, r.torque, 0.05 * r.torque) << r.drum_rpm << " / " << r.hub_rpm;
  }
}

TEST(Clutch, ZeroSlipGivesZeroDragAndTheTermFollowsTheSlip) {
  const Case c = dct_gear(4);
  const ShiftKinematics k = shift_kinematics(c.transmission, 4, 5, 3000 * kRpm);
  DragComponents clutch_only{true, false, false, false, false};
  const double w_e = k.engine_rad_s;
  EXPECT_NEAR(gear_drag(c.transmission, c.oil, clutch_only, k, w_e, c.oil.temperature_k).clutch, 0.0, 1e-12);
  EXPECT_GT(gear_drag(c.transmission, c.oil, clutch_only, k, 0.9 * w_e, c.oil.temperature_k).clutch, 0.0);
  EXPECT_LT(gear_drag(c.transmission, c.oil, clutch_only, k, 1.1 * w_e, c.oil.temperature_k).clutch, 0.0);
}

TEST(Clutch, YuanFilmWithCapillarityIsBetweenCollapseAndFullFilm) {
  const OilState s = oil_at(40);
  ClutchPack p = k2();
  p.film_model = FilmModel::Yuan;
  const double full = drag::clutch_pack_torque_isothermal_nm(k2(1e4), s.dynamic_viscosity_pa_s, s.density_kg_m3, 1776 * kRpm, 3000 * kRpm, 0);
  const double dry = drag::clutch_pack_torque_isothermal_nm(p, s.dynamic_viscosity_pa_s, s.density_kg_m3, 1776 * kRpm, 3000 * kRpm, 0);
  const double wetting = drag::clutch_pack_torque_isothermal_nm(p, s.dynamic_viscosity_pa_s, s.density_kg_m3, 1776 * kRpm, 3000 * kRpm, -2 * 0.03 / 0.2e-3);
  EXPECT_LT(dry, full);
  EXPECT_LE(wetting, dry); // a wetting meniscus (p_b < 0) pulls the film edge in (drag.md 5.2)
  EXPECT_GT(wetting, 0.0);
}

TEST(Clutch, FilmHeatingWarmsTheFilmAndLowersColdDrag) {
  const Case c = dct_gear(4);
  ClutchPack p = c.transmission.clutch2;
  const double sump = -20 + kCelsiusToKelvin;
  const drag::ClutchDrag heated = drag::clutch_pack_torque_nm(p, c.oil, sump, 2000 * kRpm, 3000 * kRpm);
  p.film_heating = false;
  const drag::ClutchDrag isothermal = drag::clutch_pack_torque_nm(p, c.oil, sump, 2000 * kRpm, 3000 * kRpm);
  EXPECT_GT(heated.film_temperature_k, sump + 1.0);
  EXPECT_LT(heated.torque_nm, isothermal.torque_nm);
  // The film temperature solves T_f = T_sump + T(T_f) |dw| / G (drag.md 5.5).
  const double g = 10 * 4 * 0.13 * kPi * (0.082 * 0.082 - 0.062 * 0.062) / 0.2e-3;
  EXPECT_NEAR(heated.film_temperature_k, sump + heated.torque_nm * 1000 * kRpm / g, 1e-3);
}

TEST(Churning, HandEvaluatedMagnitudes) {
  // drag.md 6.1: Rp 58, b 18, h 10 mm, V0 2.5 L: 0.011 N m at 1000 rpm, 0.031 at 3000 (40 degC).
  const OilState s = oil_at(40);
  EXPECT_NEAR(drag::churning_torque_nm(0.058, 0.018, 0.010, 2.5e-3, s.density_kg_m3, s.kinematic_viscosity_m2_s, 1000 * kRpm), 0.011, 0.001);
  EXPECT_NEAR(drag::churning_torque_nm(0.058, 0.018, 0.010, 2.5e-3, s.density_kg_m3, s.kinematic_viscosity_m2_s, 3000 * kRpm), 0.031, 0.002);
  const OilState cold = oil_at(-20);
  EXPECT_NEAR(drag::churning_torque_nm(0.058, 0.018, 0.010, 2.5e-3, cold.density_kg_m3, cold.kinematic_viscosity_m2_s, 3000 * kRpm), 0.043, 0.003);
}

TEST(Windage, FreeDiskBaseline) {
  // drag.md 6.2: R = 58 mm at 3000 rpm in air, about 6e-4 N m (laminar: 3.87 Re^-0.5).
  const double w = 3000 * kRpm;
  const double re = w * 0.058 * 0.058 / 1.5e-5;
  const double expected = 0.5 * 1.2 * w * w * std::pow(0.058, 5) * 3.87 / std::sqrt(re);
  EXPECT_NEAR(drag::windage_torque_nm(0.058, 1.0, 1.2, 1.5e-5, w), expected, 1e-12);
  EXPECT_NEAR(expected, 6e-4, 1.5e-4);
}

TEST(Drag, ColderOilNeverLowersAnyComponent) {
  // Every component and the total grow as the oil cools from 80 to -30 degC, except churning
  // across its laminar/turbulent switch: Changenet & Velex's two laws are chosen on Re_c and do
  // not meet (drag.md 6.1), so between 80 and 40 degC churning may fall by about 0.01 N m (1-2 %
  // of the total, docs/decisions.md). Below 40 degC it is laminar and grows like nu^0.21.
  const Case c = dct_gear(4);
  for (double engine_rpm : {1500.0, 3000.0, 6000.0}) {
    const ShiftKinematics k = shift_kinematics(c.transmission, 4, 5, engine_rpm * kRpm);
    DragBreakdown previous{};
    bool first = true;
    for (double t_c : {80.0, 40.0, 0.0, -20.0, -30.0}) {
      const DragBreakdown b = gear_drag(c.transmission, c.oil, c.drag.components, k, k.sync_shaft_rad_s, t_c + kCelsiusToKelvin);
      if (!first) {
        const std::string where = std::to_string(engine_rpm) + " rpm, " + std::to_string(t_c) + " C: ";
        EXPECT_GE(std::abs(b.clutch), std::abs(previous.clutch)) << where << "clutch";
        EXPECT_GE(std::abs(b.couette), std::abs(previous.couette)) << where << "couette";
        EXPECT_GE(std::abs(b.support_bearings), std::abs(previous.support_bearings)) << where << "supports";
        EXPECT_GE(std::abs(b.intershaft_needles), std::abs(previous.intershaft_needles)) << where << "intershaft needles";
        EXPECT_GE(std::abs(b.idler_needles), std::abs(previous.idler_needles)) << where << "idler needles";
        EXPECT_GE(std::abs(b.total()), std::abs(previous.total())) << where << "total";
        if (t_c < 40.0) {
          EXPECT_GE(std::abs(b.churning), std::abs(previous.churning)) << where << "churning";
        }
      }
      previous = b;
      first = false;
    }
  }
}

// ---- kinematics, equilibrium, inertia ----------------------------------------------------------

TEST(Dct, ReflectedInertiasOfDragTable8p4) {
  const Transmission t = dct_gear(4).transmission;
  EXPECT_NEAR(reflected_inertia_kgm2(t, 4), 0.0097, 0.01 * 0.0097); // the paper's Table 1
  const double table[] = {0.171, 0.050, 0.024, 0.0097, 0.012, 0.0068}; // two figures: 3 %
  for (int g = 1; g <= 6; ++g) EXPECT_NEAR(reflected_inertia_kgm2(t, g), table[g - 1], 0.03 * table[g - 1]) << g;
}

TEST(Dct, IdleEquilibriumIsARootOfTheShaftDrag) {
  const Case c = dct_gear(4);
  const ShiftKinematics k = shift_kinematics(c.transmission, 4, 5, 3000 * kRpm);
  const double w = idle_shaft_speed_rad_s(c.transmission, c.oil, c.drag.components, k, c.oil.temperature_k);
  auto drag_at = [&](double ws) { return gear_drag(c.transmission, c.oil, c.drag.components, k, ws, c.oil.temperature_k).total(); };
  // Bisection to 1e-7 w_e: the residual torque is at most the slope times that.
  const double slope = std::abs(drag_at(w + 0.5) - drag_at(w - 0.5));
  EXPECT_LE(std::abs(drag_at(w)), slope * 1e-7 * k.engine_rad_s);
  EXPECT_GT(drag_at(w - 1.0), 0.0);
  EXPECT_LT(drag_at(w + 1.0), 0.0);
  EXPECT_NEAR(w / kRpm, 2937, 0.01 * 2937); // drag.md 8.5
}

TEST(Dct, DefaultCaseBreakdownOfDragTable8p5) {
  // 5-4 at 3000 rpm, end of synchronisation, 40 degC, windage off as in the reference.
  const Case c = dct_gear(4, {"drag.windage=false"});
  const ShiftKinematics k = shift_kinematics(c.transmission, 4, 5, 3000 * kRpm);
  const DragBreakdown b = gear_drag(c.transmission, c.oil, c.drag.components, k, k.sync_shaft_rad_s, c.oil.temperature_k);
  EXPECT_NEAR(b.clutch, -0.40, 0.04);
  EXPECT_NEAR(b.support_bearings, -0.105, 0.01);
  EXPECT_NEAR(b.idler_needles, -0.064, 0.0064);
  EXPECT_NEAR(b.intershaft_needles, -0.050, 0.005);
  EXPECT_NEAR(b.churning, -0.021, 0.003);
  EXPECT_NEAR(b.couette, -0.006, 0.002);
  EXPECT_NEAR(b.total(), -0.64, 0.064);
}

TEST(Dct, FortyDegreeRowsOfDragTable8p5WithinTenPercent) {
  struct Row { int from, to; double td[4]; };
  const Row rows[] = {{5, 4, {-0.5, -0.64, -0.9, -1.1}}, {3, 4, {0.4, 0.3, 0.4, 0.5}},   {3, 2, {-1.8, -2.7, -3.6, -4.5}},
                      {1, 2, {1.0, 0.9, 1.1, 1.4}},      {2, 1, {-4.5, -6.8, -9.1, -11.2}}, {2, 3, {1.0, 1.2, 1.5, 1.8}},
                      {4, 3, {-1.1, -1.7, -2.2, -2.8}},  {6, 5, {-0.3, -0.5, -0.6, -0.8}}, {5, 6, {0.2, 0.3, 0.3, 0.4}}};
  const double speeds[] = {1500, 3000, 4500, 6000};
  const Case c = dct_gear(4, {"drag.windage=false"});
  for (const Row& r : rows) {
    for (int j = 0; j < 4; ++j) {
      const ShiftKinematics k = shift_kinematics(c.transmission, r.to, r.from, speeds[j] * kRpm);
      const double td = gear_drag(c.transmission, c.oil, c.drag.components, k, k.sync_shaft_rad_s, c.oil.temperature_k).total();
      // The table gives one or two figures; 10 % of the value, at least half its last digit.
      const double tol = std::max(0.10 * std::abs(r.td[j]), 0.05);
      EXPECT_NEAR(td, r.td[j], tol) << r.from << "-" << r.to << " at " << speeds[j] << " rpm";
    }
  }
}

// ---- drag maps --------------------------------------------------------------------------------

TEST(DragMap, PeakIsTheLargestOpposingDragAlongThePath) {
  // In cold oil film heating makes the peak come before synchronism (drag.md 1.2); the map must
  // find it: compare with a brute-force scan of 2000 points along the path.
  for (double t_c : {40.0, -20.0}) {
    const Case c = dct_gear(4);
    const DragMapPoint p = drag_map_point(c, 5, 3000 * kRpm, t_c + kCelsiusToKelvin);
    ASSERT_TRUE(p.valid);
    const ShiftKinematics k = shift_kinematics(c.transmission, 4, 5, 3000 * kRpm);
    double brute = -1e300;
    for (int i = 0; i <= 2000; ++i) {
      const double w = p.idle_shaft_rad_s + (k.sync_shaft_rad_s - p.idle_shaft_rad_s) * i / 2000.0;
      brute = std::max(brute, -gear_drag(c.transmission, c.oil, c.drag.components, k, w, t_c + kCelsiusToKelvin).total());
    }
    EXPECT_GE(p.peak_opposing_nm, brute - 1e-9) << t_c;
    EXPECT_NEAR(p.peak_opposing_nm, brute, 1e-6 * brute + 1e-9) << t_c;
    EXPECT_GE(p.peak_opposing_nm, p.end_opposing_nm);
    EXPECT_NEAR(p.pi_d, p.peak_opposing_nm / (c.actuator.design_force_n() * c.cone.mean_radius_m), 1e-12);
  }
}

TEST(DragMap, CoversEveryShiftIntoTheGear) {
  const Transmission t = dct_gear(4).transmission;
  EXPECT_EQ(previous_gears(t, 1), std::vector<int>{2});
  EXPECT_EQ(previous_gears(t, 4), (std::vector<int>{3, 5}));
  EXPECT_EQ(previous_gears(t, 6), std::vector<int>{5});
  const auto map = drag_map(dct_gear(4), {313.15, 253.15}, 5);
  EXPECT_EQ(map.size(), 2u * 2u * 5u);
  EXPECT_NEAR(map.front().engine_rad_s, 1000 * kRpm, 1e-9);
  EXPECT_NEAR(map[4].engine_rad_s, 6000 * kRpm, 1e-9);
}

// ---- the simulator's view --------------------------------------------------------------------

TEST(ShiftDrag, InterpolantErrorIsBelowAMilliNewtonMetre) {
  for (double t_c : {40.0, -20.0}) {
    const Case c = dct_gear(4, {"oil.temperature_c=" + std::to_string(t_c)});
    const DctShiftDrag drag(c.transmission, c.oil, c.drag.components, 4, 5, 2000 * kRpm, c.oil.temperature_k);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> slip(drag.equilibrium_slip_rad_s().value() - 10, 15.0);
    double worst = 0;
    for (int i = 0; i < 2000; ++i) {
      const double dw = slip(rng);
      worst = std::max(worst, std::abs(drag.torque_nm(dw) - drag.breakdown(dw).total()));
    }
    EXPECT_LT(worst, 1e-3) << t_c << " C";
  }
}

TEST(ShiftDrag, EquilibriumSlipOfTheDefaultCase) {
  const Case c = cases::load_case_file(test::bundled_case("paper_4th_gear.toml")).gears.front();
  const auto drag = make_shift_drag(c);
  EXPECT_NEAR(drag->equilibrium_slip_rad_s().value(), -82.1, 0.01 * 82.1); // model.md section 11
}

TEST(ShiftDrag, PeakConstantDragBoundsTheSynchronisationTime) {
  // The full drag never exceeds its peak along the path, so a constant drag at that peak
  // synchronises no faster; the same engagement with no drag at all synchronises faster still
  // only if the drag opposes everywhere.
  const Case c = cases::load_case_file(test::bundled_case("paper_4th_gear.toml")).gears.front();
  const auto full = make_shift_drag(c);
  const double slip0 = full->equilibrium_slip_rad_s().value();
  double peak = 0, least = 1e300;
  for (int i = 0; i <= 200; ++i) {
    const double opposing = -full->torque_nm(slip0 * (1 - i / 200.0)); // s = -1
    peak = std::max(peak, opposing);
    least = std::min(least, opposing);
  }
  const EngagementResult with_full = EngagementSimulator(c, *full).simulate();
  Case constant = c;
  constant.operating.initial_slip_rad_s = slip0;
  const ConstantOpposingDrag at_peak(peak, slip0);
  const ConstantOpposingDrag at_least(std::max(least, 0.0), slip0);
  const EngagementResult with_peak = EngagementSimulator(constant, at_peak).simulate();
  const EngagementResult with_least = EngagementSimulator(constant, at_least).simulate();
  ASSERT_EQ(with_full.outcome, Outcome::Engaged);
  EXPECT_GT(peak, 0.0);
  EXPECT_LE(with_full.sync_time_s, with_peak.sync_time_s);
  EXPECT_GE(with_full.sync_time_s, with_least.sync_time_s);
}

TEST(ShiftDrag, FullDragDefaultMatchesReferenceFigures) {
  // model.md section 11, full drag: phases end at 1.88, 18.39, 79.37, 93.27, 101.38, 107.93,
  // 118.73 ms; synchronisation 61.0 ms; friction work 33.3 J. Agreement within 1 %.
  const Case c = cases::load_case_file(test::bundled_case("paper_4th_gear.toml")).gears.front();
  const auto drag = make_shift_drag(c);
  const EngagementResult r = EngagementSimulator(c, *drag).simulate();
  ASSERT_EQ(r.outcome, Outcome::Engaged) << r.cause;
  const double ends_ms[] = {1.88, 18.39, 79.37, 93.27, 101.38, 107.93, 118.73};
  ASSERT_EQ(r.phases.size(), 7u);
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(r.phases[i].end_s * 1e3, ends_ms[i], 0.01 * ends_ms[i]) << name_of(r.phases[i].phase);
  EXPECT_NEAR(r.sync_time_s.value() * 1e3, 61.0, 0.61);
  EXPECT_NEAR(r.friction_work_j, 33.3, 0.333);
  EXPECT_NEAR(r.initial_slip_rad_s, -82.1, 0.821);

  // "Positive flank: 125.5 ms": the flank that turns the gear with the drag (e < 0 here, the
  // drag decelerating the gear); the total hardly depends on where on the flank (+-0.2 ms).
  EngagementSimulator sim(c, *drag);
  const double travelled = kPi / c.chamfer.teeth - r.alignment_rad.value(); // psi gained in phase 4
  for (double e_mm : {-0.6, -1.2, -1.8}) {
    const EngagementResult flank = sim.simulate(e_mm * 1e-3 / c.chamfer.pitch_radius_m - travelled);
    ASSERT_EQ(flank.indexing_case, IndexingCase::PositiveFlank) << e_mm;
    EXPECT_NEAR(flank.total_time_s.value() * 1e3, 125.5, 1.255) << e_mm;
  }
}

} // namespace
} // namespace syncopt::model
