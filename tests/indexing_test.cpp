// Gear indexing (model.md 5.2 as revised): a flank contact that pushes the sleeve back up its
// flank ends at the tip land; the loads of free flight act in contact; the cone's static limit
// is checked on entry to ring unblocking. Against the independent implementation's reference
// point and the geometry's own invariants, for several chamfer angles and both flanks.

#include <gtest/gtest.h>

#include <cmath>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/model/dct_drag.hpp"
#include "syncopt/model/drag_torque.hpp"
#include "syncopt/model/engagement.hpp"
#include "syncopt/tests/support/run_cli.hpp"

namespace syncopt::model {
namespace {

Case full_drag_case(const std::vector<std::string>& sets) {
  return cases::load_case_file(test::bundled_case("paper_4th_gear.toml"), sets).gears.front();
}

bool has_impact(const EngagementResult& r, const std::string& what) {
  for (const auto& i : r.impacts)
    if (i.what.find(what) != std::string::npos) return true;
  return false;
}

double x_h_m(const Case& c) {
  return c.sleeve.cone_contact_travel_m + c.chamfer.blocking_overlap_m / std::tan(c.chamfer.angle_rad) +
         c.sleeve.second_free_travel_m;
}

// One case, its alignment-independent prefix, and psi_0 for a gear-tooth offset e at x_h.
struct Scan {
  Case c;
  std::unique_ptr<ShiftDrag> drag;
  std::unique_ptr<EngagementSimulator> sim;
  std::shared_ptr<const EngagementSimulator::Prefix> prefix;
  double ideal_rad = 0;

  explicit Scan(const std::vector<std::string>& sets, bool trace = false) : c(full_drag_case(sets)) {
    drag = make_shift_drag(c);
    SimulationOptions o;
    o.record_trace = trace;
    sim = std::make_unique<EngagementSimulator>(c, *drag, o);
    prefix = sim->run_to_indexing();
    ideal_rad = sim->finish(*prefix).alignment_rad.value_or(kNotGiven); // absent when the run ends before indexing
  }
  // psi_0 = psi_ideal - pitch / 2 + e / R_I (the definition of the offset).
  EngagementResult at_offset(double e_m) {
    return sim->finish(*prefix, ideal_rad - kPi / c.chamfer.teeth + e_m / c.chamfer.pitch_radius_m);
  }
};

TEST(IndexingTipLand, ReferencePointOfTheIndependentImplementation) {
  // Default case, chamfer 70 deg, e = -0.30 mm: one tip-land contact, engaged in 122.4 ms.
  Scan scan({"chamfer.angle_deg=70"});
  const EngagementResult r = scan.at_offset(-0.30e-3);
  ASSERT_EQ(r.outcome, Outcome::Engaged) << r.cause;
  EXPECT_TRUE(has_impact(r, "tip land")) << "the contact must reach the tip land";
  EXPECT_NEAR(r.total_time_s.value(), 0.1224, 0.005 * 0.1224);
}

// Across a whole pitch, for three chamfer angles and both directions of the unblocking slip
// (a downshift leaves the gear turning one way at x_h, an upshift the other): the sleeve never
// goes behind x_h during indexing, each tip-land contact comes from the flank the gear's slip
// presses against the sleeve, and the phases tile the engagement.
struct FlankCase {
  const char* name;
  std::vector<std::string> sets;
};
class IndexingScan : public ::testing::TestWithParam<FlankCase> {};

TEST_P(IndexingScan, FlankLawNeverRunsPastItsFlank) {
  Scan scan(GetParam().sets, true);
  const Case& c = scan.c;
  const double x_h = x_h_m(c);
  const double pitch_m = 2 * kPi * c.chamfer.pitch_radius_m / c.chamfer.teeth;
  int tip_land = 0, tip_stall = 0, engaged = 0;
  double slip_at_xh = 0;
  for (int i = 0; i < 240; ++i) {
    const double e = -0.5 * pitch_m + (i + 0.5) * pitch_m / 240;
    const EngagementResult r = scan.at_offset(e);
    slip_at_xh = r.indexing_slip_rad_s.value();
    ASSERT_TRUE(r.outcome == Outcome::Engaged || r.outcome == Outcome::TipStall)
        << "e = " << e * 1e3 << " mm: " << name_of(r.outcome) << ": " << r.cause;
    engaged += r.outcome == Outcome::Engaged;
    tip_stall += r.outcome == Outcome::TipStall;
    for (const TraceSample& s : r.trace)
      if (s.phase == Phase::GearIndexing) {
        ASSERT_GE(s.x_m, x_h - 1e-9) << "e = " << e * 1e3 << " mm, t = " << s.t_s;
      }
    if (has_impact(r, "tip land")) {
      ++tip_land;
      // The pushed-back contact is on the flank that moves towards the sleeve tooth: d dw < 0.
      EXPECT_LT(e * r.indexing_slip_rad_s.value(), 0.0) << "e = " << e * 1e3 << " mm";
    }
    double sum = 0;
    for (const auto& p : r.phases) sum += p.end_s - p.start_s;
    EXPECT_NEAR(sum, r.end_time_s, 1e-12);
  }
  EXPECT_NE(slip_at_xh, 0.0);
  EXPECT_GT(tip_land, 2) << "contacts near the tip land must reach it";
  EXPECT_GT(engaged, 200);
  std::cout << GetParam().name << ": " << engaged << " engaged, " << tip_stall << " tip_stall, " << tip_land
            << " tip-land contacts of 240 alignments\n";
}

INSTANTIATE_TEST_SUITE_P(
    Indexing, IndexingScan,
    ::testing::Values(FlankCase{"down_60deg", {"chamfer.angle_deg=60"}}, FlankCase{"down_70deg", {"chamfer.angle_deg=70"}},
                      FlankCase{"down_80deg", {"chamfer.angle_deg=80"}},
                      FlankCase{"up_60deg", {"chamfer.angle_deg=60", "operating.previous_gear=3"}},
                      FlankCase{"up_70deg", {"chamfer.angle_deg=70", "operating.previous_gear=3"}}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(IndexingTipLand, ASleeveArrivingAtRestOnTheLandStalls) {
  // At the edge of the tip-land band the contact returns the sleeve to x_h with almost no speed,
  // so the gear, coupled to it, arrives at rest and the tip-land friction holds it: tip_stall,
  // which the flank law running on through the land reported as engaged.
  Scan scan({"chamfer.angle_deg=80"});
  int stalls = 0;
  for (int i = 0; i <= 40; ++i) {
    const EngagementResult r = scan.at_offset(-0.30e-3 - i * 0.005e-3);
    if (r.outcome != Outcome::TipStall) continue;
    ++stalls;
    EXPECT_TRUE(has_impact(r, "tip land"));
    EXPECT_EQ(r.final_phase, Phase::GearIndexing);
    EXPECT_NE(r.cause.find("tip land"), std::string::npos) << r.cause;
  }
  EXPECT_GT(stalls, 0);
}

TEST(IndexingContact, SplineFrictionAndKineticConeTorqueActInContact) {
  // model.md 5.2: the loads of free flight go on in contact. The cone torque on the gear never
  // switches off in gear indexing, and it is the kinetic torque from F_SLD there.
  Scan scan({"chamfer.angle_deg=70"}, true);
  const EngagementResult r = scan.at_offset(-1.5e-3); // a positive-flank contact far from the land
  ASSERT_EQ(r.outcome, Outcome::Engaged) << r.cause;
  ASSERT_EQ(r.indexing_case, IndexingCase::PositiveFlank);
  int in_contact = 0;
  for (const TraceSample& s : r.trace) {
    if (s.phase != Phase::GearIndexing || s.chamfer_torque_nm == 0.0) continue;
    ++in_contact;
    EXPECT_NE(s.cone_torque_nm, 0.0) << "t = " << s.t_s;
    EXPECT_LT(std::abs(s.cone_torque_nm), std::abs(s.drag_torque_nm)) << "F_SLD's cone torque is a few % of T_D";
  }
  EXPECT_GT(in_contact, 3);
}

TEST(UnblockingEntry, ConeStaticLimitIsCheckedOnEntry) {
  // At 9.5 deg (mu_C,S = 0.105) the frictionless chamfer factor 1/tan(beta) of a sleeve at rest
  // exceeds the static cone lock for microseconds: the cone slips, then locks again.
  for (const double angle : {8.5, 9.5}) {
    Scan scan({"cone.angle_deg=" + std::to_string(angle), "cone.friction_static=0.105"});
    const EngagementResult r = scan.sim->finish(*scan.prefix);
    ASSERT_EQ(r.outcome, Outcome::Engaged) << r.cause;
    EXPECT_TRUE(has_impact(r, "cone slipped at the start of unblocking")) << angle;
    EXPECT_TRUE(has_impact(r, "cone locked again")) << angle;
    for (const auto& i : r.impacts) EXPECT_GE(i.energy_loss_j, 0.0) << i.what;
  }
  // At 7 deg the static lock holds from the start.
  Scan nominal({});
  EXPECT_FALSE(has_impact(nominal.sim->finish(*nominal.prefix), "cone slipped"));
}

} // namespace
} // namespace syncopt::model

namespace syncopt::model {
namespace {

TEST(IndexingContact, ASleeveTheLoadsHoldOnAFlankIsABlockOutNotACreep) {
  // Found by the property run: a triple-cone 2nd gear in 15 degC oil, 3-2 downshift. On the
  // negative flank the drag, the spline friction and its kinetic cone torque hold the sleeve
  // against the full chamfer friction; the smoothed friction let it creep at 0.5 mm/s until
  // t_max (reported as a timeout) instead of stopping: a block-out.
  std::vector<std::string> sets;
  for (const char* kv : {"operating.previous_gear=3", "oil.temperature_c=15", "cone.angle_deg=8.03", "cone.mean_diameter_mm=82.4",
                         "cone.count=3", "cone.friction_dynamic=0.1056", "cone.friction_static=0.1156", "chamfer.angle_deg=57.55",
                         "chamfer.friction=0.0962", "operating.engine_speed_rpm=1281.5"})
    sets.push_back(std::string("gears.2.") + kv);
  sets.push_back("synchronisers.S24.chamfer.pitch_diameter_mm=104.3"); // the sleeve is gear 4's too
  const Case c = cases::load_case_file(test::bundled_case("dct6.toml"), sets).gear(2);
  const auto drag = make_shift_drag(c);
  const EngagementResult r = EngagementSimulator(c, *drag).simulate(0.007);
  EXPECT_EQ(r.indexing_case, IndexingCase::NegativeFlank);
  EXPECT_EQ(r.outcome, Outcome::BlockOut) << name_of(r.outcome) << ": " << r.cause;
  EXPECT_EQ(r.final_phase, Phase::GearIndexing);
  EXPECT_NE(r.cause.find("sleeve stopped on the gear chamfer"), std::string::npos) << r.cause;
  EXPECT_LT(r.end_time_s, 0.2) << "decided when the sleeve stops, not at t_max";
}

TEST(IndexingContact, ASleeveStoppedOnAFlankWaitsForTheChambersThenDrivesOn) {
  // Issue 36 item 5, found against the independent model: 5-4, two cones, 0 degC, 3000 rpm,
  // 40 bar, negative flank at e = +1.96 mm. The sleeve stops 35 us after the flank impact with
  // F_H = 128 N while the apply chamber refills (about 263 N drives it on): a block-out at
  // 60.38 ms before; the reference engages at 69.54 ms.
  const Case c = full_drag_case({"cone.count=2", "oil.temperature_c=0", "operating.engine_speed_rpm=3000",
                                 "actuator.supply_pressure_bar=40"});
  const auto drag = make_shift_drag(c);
  const EngagementResult r = EngagementSimulator(c, *drag).simulate(0.009274232984636218);
  ASSERT_EQ(r.outcome, Outcome::Engaged) << name_of(r.outcome) << ": " << r.cause;
  EXPECT_EQ(r.indexing_case, IndexingCase::NegativeFlank);
  EXPECT_TRUE(has_impact(r, "held on the gear flank")) << "the sleeve must stop on the flank and be held";
  EXPECT_NEAR(r.total_time_s.value(), 0.06954, 0.005 * 0.06954);
}

TEST(IndexingContact, AFlankStallTheSettledForceCannotDriveOnIsKept) {
  // The true stalls: the default case with three cones at -20 degC, 5000 rpm and 40 bar holds the
  // sleeve on a flank with F_H at the settled force (P_IN A_S less the leakage) below what drives
  // it on. Decided when the sleeve stops (the hold cannot release), not at t_max.
  const Case c = full_drag_case({"cone.count=3", "oil.temperature_c=-20", "operating.engine_speed_rpm=5000",
                                 "actuator.supply_pressure_bar=40"});
  const auto drag = make_shift_drag(c);
  EngagementSimulator sim(c, *drag);
  const auto prefix = sim.run_to_indexing();
  int stalls = 0, engaged = 0;
  for (int i = 0; i < 64; ++i) {
    const EngagementResult r = sim.finish(*prefix, 2 * kPi / c.chamfer.teeth * i / 64);
    if (r.outcome == Outcome::Engaged) ++engaged;
    if (r.outcome != Outcome::BlockOut || r.final_phase != Phase::GearIndexing) continue;
    ++stalls;
    EXPECT_NE(r.cause.find("more than the settled"), std::string::npos) << r.cause;
    EXPECT_LT(r.end_time_s, 0.5 * c.solver.max_time_s) << "decided at the stop";
    ASSERT_TRUE(r.failure_margin.has_value());
    EXPECT_LT(*r.failure_margin, 0.0);
  }
  EXPECT_GT(stalls, 5);
  EXPECT_GT(engaged, 30);
}

TEST(UnblockingHold, AForceThatSettlesBelowTheUnblockingNeedIsABlockOut) {
  // Between k R_I (F_H,settled - F_c) and k R_I (P_IN A_S - F_c) the end-of-synchronisation check
  // passes, but the hold before unblocking never releases: the leakage keeps F_H below P_IN A_S.
  Scan scan({"drag.model=constant", "drag.constant_nm=9.29", "operating.initial_slip_rad_s=-82.1"});
  const EngagementResult r = scan.sim->finish(*scan.prefix);
  ASSERT_NE(r.outcome, Outcome::Engaged);
  EXPECT_EQ(r.outcome, Outcome::BlockOut) << name_of(r.outcome) << ": " << r.cause;
  EXPECT_EQ(r.final_phase, Phase::RingUnblocking);
}

} // namespace
} // namespace syncopt::model
