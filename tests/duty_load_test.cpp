// A drive cycle's engagements placed in the transmission and priced with the design (docs/model.md
// (M42), (M43)): the engine speed from the road, the slip from the idle shaft's equilibrium, the
// friction work against the simulated engagement, crossings of a shared sleeve, the life.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/commands/duty.hpp"
#include "syncopt/model/dct_drag.hpp"
#include "syncopt/model/drag_map.hpp"
#include "syncopt/model/drag_torque.hpp"
#include "syncopt/model/engagement.hpp"
#include "syncopt/model/oil.hpp"
#include "syncopt/tests/support/run_cli.hpp"

namespace syncopt {
namespace {

// The paper's engagement (5-4 at 2000 rpm, 40 degC) as a logged cycle would give it: the road
// speed that 5th gear at 2000 rpm drives, the engine speed and oil temperature logged.
duty::SynchroniserEngagement papers_engagement(const model::Case& c, double tyre_radius_m) {
  const model::Transmission& t = c.transmission;
  duty::SynchroniserEngagement e;
  e.gear = 4;
  e.engaged_gear = 5;
  e.direction = duty::Direction::Down;
  e.engine_speed_rad_s = 2000 * model::kRadSPerRpm;
  e.oil_temperature_k = 40 + model::kCelsiusToKelvin;
  e.vehicle_speed_m_s = e.engine_speed_rad_s / (t.gear_ratios[4] * t.final_drives[4]) * tyre_radius_m;
  return e;
}

// (M43) integrates the cone's work over the slip with the force F_A held from contact and the drag
// as the path meets it: for the paper's engagement it must meet the simulated cone work (33.41 J;
// the simulated force reaches F_A before contact, so only the indexing's small slip and the
// quadrature differ: 0.03 % today, 0.5 % allowed). The slip is the drag map's own (the same
// equilibrium the simulator starts from).
TEST(DutyLoad, TheClosedFormWorkMeetsTheSimulatedEngagement) {
  const cases::CaseSet set = cases::load_case_file(test::bundled_case("paper_4th_gear.toml"));
  const model::Case& c = set.gears.front();
  ASSERT_TRUE(c.vehicle.tyre_rolling_radius_m);
  const double r = *c.vehicle.tyre_rolling_radius_m;
  const commands::EngagementLoad load = commands::engagement_load(c, papers_engagement(c, r), r);
  const model::DragMapPoint p = model::drag_map_point(c, 5, 2000 * model::kRadSPerRpm, 40 + model::kCelsiusToKelvin);
  EXPECT_NEAR(load.initial_slip_rad_s, p.initial_slip_rad_s, 1e-9 * std::abs(p.initial_slip_rad_s));
  EXPECT_DOUBLE_EQ(load.opposing_drag_nm, p.peak_opposing_nm);
  const std::unique_ptr<model::ShiftDrag> drag = model::make_shift_drag(c);
  const model::EngagementResult sim = model::EngagementSimulator(c, *drag).simulate();
  ASSERT_EQ(sim.outcome, model::Outcome::Engaged);
  EXPECT_NEAR(load.initial_slip_rad_s, sim.initial_slip_rad_s, 1e-6 * std::abs(sim.initial_slip_rad_s));
  EXPECT_NEAR(load.friction_work_j, sim.friction_work_j, 0.005 * sim.friction_work_j);
  const double kinetic_j = 0.5 * model::reflected_inertia_kgm2(c) * p.initial_slip_rad_s * p.initial_slip_rad_s;
  EXPECT_GT(load.friction_work_j, kinetic_j) << "the drag opposes: the cone does more than the slip's energy";
}

// (M42): unlogged, the engine turns at the road speed times the gear driving's ratios, at least
// idle (a launch slips its clutch), at most the maximum; in neutral at idle. The oil is the case's.
TEST(DutyLoad, TheEngineSpeedFollowsTheRoadAndTheGearDriving) {
  const cases::CaseSet set = cases::load_case_file(test::bundled_case("dct6.toml"));
  const model::Case& c = set.gear(4);
  const model::Transmission& t = c.transmission;
  const double r = 0.3;
  duty::SynchroniserEngagement e;
  e.gear = 4;
  e.engaged_gear = 3;
  e.engine_speed_rad_s = model::kNotGiven;
  e.oil_temperature_k = model::kNotGiven;
  e.vehicle_speed_m_s = 50 / 3.6;
  commands::EngagementLoad load = commands::engagement_load(c, e, r);
  EXPECT_FALSE(load.engine_speed_logged);
  EXPECT_NEAR(load.engine_speed_rad_s, e.vehicle_speed_m_s / r * t.final_drives[2] * t.gear_ratios[2], 1e-9);
  EXPECT_DOUBLE_EQ(load.oil_temperature_k, c.oil.temperature_k);
  EXPECT_GT(load.friction_work_j, 0);
  e.vehicle_speed_m_s = 1 / 3.6;
  EXPECT_DOUBLE_EQ(commands::engagement_load(c, e, r).engine_speed_rad_s, t.idle_engine_speed_rad_s);
  e.vehicle_speed_m_s = 400 / 3.6;
  EXPECT_DOUBLE_EQ(commands::engagement_load(c, e, r).engine_speed_rad_s, t.max_engine_speed_rad_s);
  e.engaged_gear = 0;
  e.gear = 1;
  e.vehicle_speed_m_s = 0;
  load = commands::engagement_load(set.gear(1), e, r);
  EXPECT_DOUBLE_EQ(load.engine_speed_rad_s, t.idle_engine_speed_rad_s);
  EXPECT_GT(std::abs(load.initial_slip_rad_s), 0) << "at rest the idle shaft spins, the sleeve does not";
}

// A trace worked by hand on dct6 (S13 holds 1 and 3 on IS1, S24 2 and 4 on IS2): at rest 1 is
// preselected (from neutral), accelerating 2 (IS2 held nothing), then in 2nd 3 on IS1, whose
// sleeve leaves 1: a crossing; in 3rd, 4 leaves 2 on S24: a crossing. Over the life each count
// scales by life / distance.
TEST(DutyLoad, AnEngagementFromTheSleevesOtherSideIsACrossing) {
  const std::filesystem::path dir = test::scratch_dir("duty_load");
  test::write_text(dir / "trace.csv", "time_s,gear,vehicle_speed_kmh\n0,0,0\n1,1,0\n2,1,5\n3,1,10\n4,2,15\n5,2,20\n6,3,25\n7,3,30\n");
  const cases::CaseSet set = cases::load_case_file(test::bundled_case("dct6.toml"));
  commands::DutyOptions o;
  o.cycle = dir / "trace.csv";
  const commands::DutyResult r = commands::duty(set, o);
  ASSERT_EQ(r.total(), 4);
  const int gears[] = {1, 2, 3, 4};
  const bool crossing[] = {false, false, true, true};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(r.count.engagements[k].gear, gears[k]);
    EXPECT_EQ(r.loads[k].from_other_side, crossing[k]) << "gear " << gears[k];
  }
  EXPECT_EQ(r.gears[2].synchroniser, "S13");
  EXPECT_EQ(r.gears[2].from_other_side, 1);
  ASSERT_TRUE(r.life_distance_m);
  ASSERT_TRUE(r.over_life(1.0));
  EXPECT_NEAR(*r.over_life(r.gears[3].up), r.gears[3].up * *r.life_distance_m / r.count.distance_m, 1e-9);
  double work = 0;
  for (int k = 0; k < 4; ++k)
    if (r.count.engagements[k].gear == 3) work += r.loads[k].friction_work_j;
  EXPECT_DOUBLE_EQ(r.gears[2].friction_work_j, work);
  std::filesystem::remove_all(dir);
}

// Without the tyre's radius a cycle's road speed places nothing: refused, naming the key.
TEST(DutyLoad, ACaseWithoutTheTyreRadiusIsRefusedNamingTheKey) {
  std::string text = test::read_text(test::bundled_case("dct6.toml"));
  const std::string key = "tyre_rolling_radius_mm = 316.0";
  ASSERT_NE(text.find(key), std::string::npos);
  text.replace(text.find(key), key.size(), "");
  const cases::CaseSet set = cases::load_case_text(text, "no_tyre.toml");
  commands::DutyOptions o;
  o.cycle = test::bundled_case("cycles/example_cycle.csv");
  try {
    commands::duty(set, o);
    FAIL() << "a cycle was placed without the tyre radius";
  } catch (const commands::OptionsError& e) {
    EXPECT_NE(std::string(e.what()).find("vehicle.tyre_rolling_radius_mm"), std::string::npos) << e.what();
  }
}

} // namespace
} // namespace syncopt
