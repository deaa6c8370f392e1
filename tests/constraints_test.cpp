// Constraint modules (model.md section 8): hand-evaluated values, margins that change sign exactly
// where the condition flips, analytic gradients against finite differences, and worst points
// that are the true maxima of the map.

#include <gtest/gtest.h>

#include <cmath>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/constraints/assessment.hpp"
#include "syncopt/constraints/registry.hpp"
#include "syncopt/constraints/closed_form.hpp"
#include "syncopt/model/engagement.hpp"
#include "syncopt/model/synchroniser_laws.hpp"
#include "syncopt/tests/support/run_cli.hpp"

namespace syncopt::constraints {
namespace {

constexpr double kDeg = model::kPi / 180;

model::Case gear_case(int gear, const std::vector<std::string>& sets = {}) {
  return cases::load_case_file(test::bundled_case("dct6.toml"), sets).gear(gear);
}

TEST(ConeLock, HandValueOfTable1) {
  const ConstraintResult r = cone_lock(gear_case(4));
  EXPECT_NEAR(r.value, 0.11 / std::sin(7 * kDeg), 1e-12); // 0.9026
  EXPECT_NEAR(r.limit, 0.95, 1e-12);
  EXPECT_NEAR(r.margin, (0.95 - 0.9026) / 0.95, 1e-4);
}

TEST(ConeLock, FailsWhenStaticFrictionExceedsSinAlphaTimesTheMargin) {
  // The margin is zero where mu_C,S = 0.95 sin(alpha): alpha = asin(0.11 / 0.95) = 6.650 deg.
  const double flip = std::asin(0.11 / 0.95) / kDeg;
  EXPECT_GT(cone_lock(gear_case(4, {"cone.angle_deg=" + std::to_string(flip + 0.01)})).margin, 0);
  EXPECT_LT(cone_lock(gear_case(4, {"cone.angle_deg=" + std::to_string(flip - 0.01)})).margin, 0);
  // With no margin it is the paper's mu_C < sin(alpha): at 7 deg mu_C,S = 0.125 breaches it.
  EXPECT_LT(cone_lock(gear_case(4, {"constraints.lock_margin=0", "cone.friction_static=0.125"})).margin, 0);
  EXPECT_GT(cone_lock(gear_case(4, {"constraints.lock_margin=0", "cone.friction_static=0.12"})).margin, 0);
}

TEST(Blocking, HandValueAndFlip) {
  // Low end of a 10 % scatter: mu_C 0.09, mu_I 0.09; k(60, 0.09) = (1 - 0.09 tan60) / (tan60 + 0.09).
  const model::Case c = gear_case(4);
  const double k = (1 - 0.09 * std::tan(60 * kDeg)) / (std::tan(60 * kDeg) + 0.09);
  const double expected = k * 0.060 * std::sin(7 * kDeg) / (0.09 * 0.0475);
  const ConstraintResult r = blocking(c);
  EXPECT_NEAR(r.value, expected, 1e-12);
  EXPECT_GT(r.margin, 0);
  // A blunt 45 deg frictionless chamfer blocks harder than the cone holds: early unblocking.
  EXPECT_LT(blocking(gear_case(4, {"chamfer.angle_deg=45", "chamfer.friction=0"})).margin, 0);
}

TEST(Constraints, ClosedFormGradientsMatchFiniteDifferences) {
  const model::Case c = gear_case(4);
  const std::vector<model::DragMapPoint> map = model::drag_map(c, {313.15}, 5);
  const model::DesignVector x0 = model::design_of(c);
  using Fn = std::function<ConstraintResult(const model::Case&)>;
  const std::vector<std::pair<std::string, Fn>> modules = {
      {"cone_lock", [](const model::Case& d) { return cone_lock(d); }},
      {"blocking", [](const model::Case& d) { return blocking(d); }},
      {"sync_capacity", [&](const model::Case& d) { return sync_capacity(d, map); }},
      {"block_out", [&](const model::Case& d) { return block_out(d, map); }},
      {"indexing", [&](const model::Case& d) { return indexing(d, map); }},
      {"geometry", [](const model::Case& d) { return geometry(d); }},
      {"cone_pressure", [](const model::Case& d) { return cone_pressure(d); }},
  };
  for (const auto& [name, fn] : modules) {
    const ConstraintResult r = fn(c);
    ASSERT_TRUE(r.gradient) << name;
    for (const model::DesignVariableInfo& v : model::design_variables()) {
      const double step = v.si_unit == "rad" ? 1e-6 : 1e-7; // rad or m
      model::DesignVector up = x0, down = x0;
      up[v.id] += step;
      down[v.id] -= step;
      const double fd = (fn(model::with_design(c, up)).margin - fn(model::with_design(c, down)).margin) / (2 * step);
      // Central differences: truncation O(h^2) and rounding 1e-16 / h; 1e-5 relative plus a floor.
      EXPECT_NEAR((*r.gradient)[v.id], fd, 1e-5 * std::abs(fd) + 1e-6) << name << " variable " << v.name;
    }
  }
}

TEST(Constraints, WorstPointIsTheBruteForceMaximumOfTheMap) {
  const model::Case c = gear_case(2);
  const std::vector<model::DragMapPoint> map = model::drag_map(c, {313.15, 273.15}, 7);
  const ConstraintResult sync = sync_capacity(c, map), out = block_out(c, map), index = indexing(c, map);
  double peak = -1e300, end = -1e300, magnitude = -1e300;
  const model::DragMapPoint* at_peak = nullptr;
  for (const auto& p : map) {
    if (p.peak_opposing_nm > peak) peak = p.peak_opposing_nm, at_peak = &p;
    end = std::max(end, p.end_opposing_nm);
    magnitude = std::max(magnitude, std::abs(p.end_opposing_nm));
  }
  EXPECT_DOUBLE_EQ(sync.value, peak);
  EXPECT_DOUBLE_EQ(out.value, end);
  EXPECT_DOUBLE_EQ(index.value, magnitude);
  ASSERT_TRUE(sync.worst);
  EXPECT_EQ(sync.worst->previous_gear, at_peak->previous_gear);
  EXPECT_NEAR(sync.worst->engine_speed_rpm, at_peak->engine_rad_s * 60 / (2 * model::kPi), 1e-9);
  EXPECT_NEAR(sync.worst->oil_temp_c, at_peak->oil_temperature_k - 273.15, 1e-9);
}

TEST(Constraints, DragMarginsChangeSignWhereTheDragMeetsTheLimit) {
  // T_C,max of 4th gear at low friction: 0.09 x 353.4 N x 0.0475 m / sin 7 deg; with a 10 % margin.
  const model::Case c = gear_case(4);
  const double limit = 0.9 * 0.09 * c.actuator.hydraulic_force_limit_n() * 0.0475 / std::sin(7 * kDeg);
  model::DragMapPoint p;
  p.gear = 4;
  p.previous_gear = 5;
  for (double factor : {0.999, 1.001}) {
    p.peak_opposing_nm = factor * limit;
    const ConstraintResult r = sync_capacity(c, {p});
    EXPECT_NEAR(r.limit, limit, 1e-9);
    EXPECT_EQ(r.satisfied(), factor < 1) << factor;
  }
}

TEST(Geometry, RadiusRatioAndPackage) {
  EXPECT_GT(geometry(gear_case(4)).margin, 0); // 120 / 95 = 1.263
  const ConstraintResult wide = geometry(gear_case(4, {"chamfer.pitch_diameter_mm=130"})); // 1.368
  EXPECT_LT(wide.margin, 0);
  EXPECT_NE(wide.detail.find("R_I / R_C below its maximum"), std::string::npos);
  const ConstraintResult long_travel = geometry(gear_case(4, {"bounds.max_sleeve_travel_mm=8"})); // travel 8.44 mm
  EXPECT_LT(long_travel.margin, 0);
  EXPECT_NE(long_travel.detail.find("sleeve travel"), std::string::npos);
}

TEST(Package, HandValuesOfTheFourthGear) {
  // model.md (M36)-(M40) by hand, dct6's package: a_4 = 42 mm (1 + 1 / 0.902) = 88.563 mm; gear 4
  // is on IS2 (21 mm); the sleeve's outer radius 60 + 4 mm against 88.563 - 21 - 1 mm.
  const std::vector<ConstraintResult> terms = package_terms(gear_case(4));
  ASSERT_EQ(terms.size(), 3u);
  const double room_mm = 42.0 * (1 + 1 / 0.902) - 21.0 - 1.0;
  EXPECT_EQ(terms[0].condition, "package_outer_radius");
  EXPECT_NEAR(terms[0].value, 0.064, 1e-15);
  EXPECT_NEAR(terms[0].limit, room_mm * 1e-3, 1e-15);
  EXPECT_NEAR(terms[0].margin, (room_mm - 64.0) / room_mm, 1e-12); // 3.85 %
  EXPECT_EQ(terms[1].condition, "package_inner_radius"); // single cone: 47.5 - 4 / 2 mm above the 30 mm hub
  EXPECT_NEAR(terms[1].value, 0.0455, 1e-15);
  EXPECT_NEAR(terms[1].margin, (45.5 - 30.0) / 30.0, 1e-12);
  // The sleeve travel of model.md's validation table (8.444 mm) and the cone face's axial width.
  EXPECT_EQ(terms[2].condition, "package_axial");
  EXPECT_NEAR(terms[2].value, 8.444e-3 + 8e-3 * std::cos(7 * kDeg), 1e-6);
  EXPECT_NEAR(terms[2].limit, 0.018, 1e-15);
  EXPECT_EQ(package(gear_case(4)).condition, "package_outer_radius"); // the worst of the three
  // A triple cone nests three layers: gear 1's innermost lies at 50 - 3 x 4 / 2 mm.
  EXPECT_NEAR(package_terms(gear_case(1))[1].value, 0.044, 1e-15);
}

TEST(Package, TheOuterMarginChangesSignWhereTheSleeveMeetsTheInputShaftsRoom) {
  // Gear 4: R_I + 4 mm = 66.563 mm at a pitch diameter of 125.126 mm; gear 2 (a_2 = 86.293 mm,
  // same shaft): 120.586 mm. Each gear's own centre distance sets its limit.
  for (const auto& [number, flip_mm] : {std::pair{4, 2 * (42.0 * (1 + 1 / 0.902) - 26.0)}, std::pair{2, 2 * (58.0 * (1 + 1 / 2.05) - 26.0)}}) {
    const int gear = number; // clang 14 cannot capture a structured binding
    const auto margin = [&](double d_mm) {
      return package_terms(gear_case(gear, {"chamfer.pitch_diameter_mm=" + std::to_string(d_mm)}))[0].margin;
    };
    EXPECT_GT(margin(flip_mm - 0.01), 0) << gear;
    EXPECT_LT(margin(flip_mm + 0.01), 0) << gear;
  }
  // The 140 mm pitch diameter every dct6 optimum took before the package: no gear has room for it.
  for (int gear = 1; gear <= 6; ++gear)
    EXPECT_LT(package(gear_case(gear, {"chamfer.pitch_diameter_mm=140"})).margin, 0) << gear;
}

TEST(Package, EveryConditionsGradientMatchesFiniteDifferences) {
  for (int gear : {1, 4}) {
    const model::Case c = gear_case(gear);
    const model::DesignVector x0 = model::design_of(c);
    const std::vector<ConstraintResult> terms = package_terms(c);
    for (std::size_t k = 0; k < terms.size(); ++k)
      for (const model::DesignVariableInfo& v : model::design_variables()) {
        const double step = v.si_unit == "rad" ? 1e-6 : 1e-7;
        model::DesignVector up = x0, down = x0;
        up[v.id] += step;
        down[v.id] -= step;
        const double fd = (package_terms(model::with_design(c, up))[k].margin - package_terms(model::with_design(c, down))[k].margin) / (2 * step);
        EXPECT_NEAR((*terms[k].gradient)[v.id], fd, 1e-5 * std::abs(fd) + 1e-6) << terms[k].condition << " " << v.name;
      }
  }
}

TEST(Package, TheLoaderRefusesAPackageWithoutRoomOrWithoutOneRadiusPerInputShaft) {
  EXPECT_THROW(gear_case(4, {"package.input_shaft_radius_mm=[18.0, 21.0, 25.0]"}), cases::CaseError);
  try {
    gear_case(4, {"package.input_shaft_radius_mm=[18.0, 90.0]"});
    FAIL() << "a 90 mm input shaft leaves no room";
  } catch (const cases::CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("package.input_shaft_radius_mm"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("leaves no room"), std::string::npos) << e.what();
  }
}

TEST(ConePressure, TheHandValueIsTheSimulatedPeakOfABlockedRing) {
  // (M41) for the paper's 4th gear: 353.4 N / (2 pi 47.5 mm 8 mm sin 7 deg) = 1.215 N/mm^2, the
  // issue's 1.21. The engagement's largest pressure in phase 2 comes within 0.3 % of it from
  // below: the held sleeve's apply chamber settles under the supply by the leakage flow.
  const model::Case c = gear_case(4);
  const ConstraintResult r = cone_pressure(c);
  const double hand = c.actuator.hydraulic_force_limit_n() / (2 * model::kPi * 47.5 * 8.0 * std::sin(7 * kDeg));
  EXPECT_NEAR(r.value, hand, 1e-12);
  EXPECT_NEAR(r.value, 1.21, 0.005);
  EXPECT_NEAR(r.limit, 3.0, 1e-12);
  EXPECT_NEAR(r.margin, (3.0 - hand) / 3.0, 1e-12);
  const model::EngagementResult run = model::EngagementSimulator(c, *model::make_shift_drag(c)).simulate();
  EXPECT_LE(run.max_cone_pressure_n_mm2, r.value);
  EXPECT_GT(run.max_cone_pressure_n_mm2, 0.997 * r.value);
  // The margin changes sign where the allowed pressure meets the value.
  EXPECT_GT(cone_pressure(gear_case(4, {"constraints.max_cone_pressure_n_mm2=1.22"})).margin, 0);
  EXPECT_LT(cone_pressure(gear_case(4, {"constraints.max_cone_pressure_n_mm2=1.20"})).margin, 0);
}

TEST(Thermal, SpecificWorkPerSurfaceOfTheDefaultShift) {
  const model::Case c = gear_case(4, {"constraints.max_specific_work_j_mm2=0.01"});
  const auto shifts = simulate_design_shifts(c, c.oil.temperature_k);
  const ConstraintResult r = thermal(c, shifts);
  // Design shift: 33.4 J over 2 pi x 47.5 mm x 8 mm = 2388 mm^2: 0.0140 J/mm^2 > 0.01.
  ASSERT_EQ(shifts.size(), 2u); // 4th gear lists a kick-down at 4000 rpm
  EXPECT_NEAR(shifts[0].result.specific_friction_work_j_mm2, 33.4 / (2 * model::kPi * 47.5 * 8), 0.01 * 0.014);
  EXPECT_LT(r.margin, 0);
  EXPECT_NE(r.detail.find("specific friction work"), std::string::npos);
  // The worst of the two shifts: the kick-down, with more slip to remove.
  const double worst = std::max(shifts[0].result.specific_friction_work_j_mm2, shifts[1].result.specific_friction_work_j_mm2);
  EXPECT_NEAR(r.value, worst * 1e6, 1e-9 * r.value);
  EXPECT_NE(r.worst->what.find("severe shift"), std::string::npos);
  // A double cone shares the work: half per surface.
  const model::Case twin = gear_case(4, {"cone.count=2", "constraints.max_specific_work_j_mm2=0.01"});
  const ConstraintResult shared = thermal(twin, simulate_design_shifts(twin, twin.oil.temperature_k));
  EXPECT_GT(shared.margin, r.margin);
}

TEST(Assessment, DefaultFourthGearIsFeasibleAndReportsItsEngagement) {
  const GearAssessment a = assess_gear(gear_case(4));
  EXPECT_TRUE(a.feasible);
  EXPECT_EQ(a.constraints.size(), constraints_for(a.design).size()); // every constraint of the one list that judges it, whatever its length
  EXPECT_NEAR(a.engagement_time_s.value(), 0.1188, 0.002);
}

} // namespace
} // namespace syncopt::constraints
