// The engagement simulator against model.md section 7's analytic reductions, an energy
// balance, the reference figures of section 11, and every outcome of section 5.4.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/model/dct_drag.hpp"
#include "syncopt/model/drag_torque.hpp"
#include "syncopt/model/engagement.hpp"
#include "syncopt/model/oil.hpp"
#include "syncopt/model/synchroniser_laws.hpp"
#include "syncopt/tests/support/run_cli.hpp"

namespace syncopt::model {
namespace {

// The default case with the paper's constant 2 N m drag (model.md section 11's constant-drag
// figures start from the full model's idle equilibrium, -82.1 rad/s): the drag of the analytic
// reductions, with a sign that does not change along the engagement.
Case default_case(const std::vector<std::string>& sets = {}) {
  std::vector<std::string> all = {"drag.model=constant", "operating.initial_slip_rad_s=-82.1"};
  all.insert(all.end(), sets.begin(), sets.end());
  return cases::load_case_file(test::bundled_case("paper_4th_gear.toml"), all).gears.front();
}

EngagementResult run(const Case& c, std::optional<double> alignment = std::nullopt, SimulationOptions options = {}) {
  const auto drag = make_shift_drag(c);
  EngagementSimulator sim(c, *drag, options);
  return sim.simulate(alignment);
}

double phase_length(const EngagementResult& r, Phase p) {
  for (const auto& rec : r.phases)
    if (rec.phase == p) return rec.end_s - rec.start_s;
  return kNotGiven;
}

void expect_finite_trace(const EngagementResult& r) {
  ASSERT_FALSE(r.trace.empty());
  for (const TraceSample& s : r.trace)
    for (double v : {s.t_s, s.x_m, s.v_m_s, s.p1_pa, s.p2_pa, s.slip_rad_s, s.cone_torque_nm, s.chamfer_torque_nm,
                     s.drag_torque_nm, s.sleeve_force_n})
      ASSERT_TRUE(std::isfinite(v)) << "at t = " << s.t_s;
}

// Alignment psi_0 that puts the gear-tooth offset at x_h at `psi_at_xh` (the default run
// reports psi_0 for psi(x_h) = pi / z; phases 0-4 do not depend on it).
double alignment_for(const Case& c, double psi_at_xh) {
  const double ideal = run(c).alignment_rad.value();
  return psi_at_xh - kPi / c.chamfer.teeth + ideal;
}

// ---- analytic reductions (model.md section 7) ------------------------------------------------

TEST(Engagement, HeldForceSynchronisationMatchesCorrectedEq23) {
  const Case c = default_case();
  SimulationOptions held;
  held.hold_supply_force = true;
  const EngagementResult r = run(c, std::nullopt, held);
  ASSERT_EQ(r.outcome, Outcome::Engaged) << r.cause;
  const double t_c = laws::cone_lever_m(c.cone) * c.cone.friction_dynamic * c.actuator.hydraulic_force_limit_n();
  const double t_d = -c.drag.constant_torque_nm; // opposing a negative slip
  const double expected = laws::analytic_sync_time_s(r.contact_slip_rad_s.value(), reflected_inertia_kgm2(c), t_c, t_d);
  // Held force and constant drag make phase 2 exactly eq 23: only solver error remains (0.1 %).
  EXPECT_NEAR(r.sync_time_s.value(), expected, 1e-3 * expected);
}

TEST(Engagement, HeldForceUnblockingMatchesCorrectedEq24) {
  // Negligible sleeve mass, no losses (model.md section 7).
  const Case c = default_case({"sleeve.mass_kg=1e-3", "losses.coulomb_force_n=0", "losses.viscous_ns_per_m=0"});
  SimulationOptions held;
  held.hold_supply_force = true;
  const EngagementResult r = run(c, std::nullopt, held);
  ASSERT_EQ(r.outcome, Outcome::Engaged) << r.cause;
  const double t_b = laws::chamfer_factor(c.chamfer.angle_rad, c.chamfer.friction) * c.actuator.hydraulic_force_limit_n() *
                     c.chamfer.pitch_radius_m;
  const double delta = c.chamfer.blocking_overlap_m / c.chamfer.pitch_radius_m;
  const double expected = laws::analytic_unblock_time_s(delta, reflected_inertia_kgm2(c) + c.ring.inertia_kgm2, t_b,
                                                        c.drag.constant_torque_nm);
  // 0.5 %: the sleeve mass (1e-3 kg against an effective 10 kg) and the smooth sign of the
  // chamfer friction at start-up are the only departures from eq 24.
  EXPECT_NEAR(phase_length(r, Phase::RingUnblocking), expected, 5e-3 * expected);
}

TEST(Engagement, ConeFrictionWorkBalancesKineticEnergyAndDragWork) {
  const EngagementResult r = run(default_case());
  ASSERT_EQ(r.outcome, Outcome::Engaged);
  const double kinetic = 0.5 * reflected_inertia_kgm2(default_case()) * r.contact_slip_rad_s.value() * r.contact_slip_rad_s.value();
  const double expected = kinetic + r.sync_drag_work_j;
  EXPECT_GT(r.sync_drag_work_j, 0.0); // the constant drag opposes: the cone absorbs its work too
  EXPECT_NEAR(r.sync_friction_work_j, expected, 5e-3 * expected);
}

// ---- reference figures (model.md section 11) --------------------------------------------------

TEST(Engagement, ConstantDragDefaultMatchesReferenceWithinOnePercent) {
  const EngagementResult r = run(default_case());
  ASSERT_EQ(r.outcome, Outcome::Engaged) << r.cause;
  EXPECT_NEAR(r.sync_time_s.value(), 73.1e-3, 0.01 * 73.1e-3);
  EXPECT_NEAR(r.total_time_s.value(), 132.3e-3, 0.01 * 132.3e-3);
  EXPECT_NEAR(r.sleeve_travel_m, 8.44e-3, 0.01 * 8.44e-3);
  EXPECT_NEAR(r.peak_p1_pa, 2.0e6, 0.01 * 2.0e6);
  EXPECT_NEAR(r.phases[0].end_s, 1.88e-3, 0.01 * 1.88e-3); // phase 0 does not depend on the drag
}

TEST(Engagement, ToleranceRefinementChangesTotalTimeByLessThanAThousandth) {
  const EngagementResult coarse = run(default_case({"solver.relative_tolerance=1e-6"}));
  const EngagementResult fine = run(default_case({"solver.relative_tolerance=1e-9"}));
  ASSERT_EQ(coarse.outcome, Outcome::Engaged);
  ASSERT_EQ(fine.outcome, Outcome::Engaged);
  EXPECT_NEAR(coarse.total_time_s.value(), fine.total_time_s.value(), 1e-3 * fine.total_time_s.value());
}

// ---- phases and events ----------------------------------------------------------------------

TEST(Engagement, PhasesOccurInOrderAndTileTheEngagement) {
  SimulationOptions traced;
  traced.record_trace = true;
  const EngagementResult r = run(default_case(), std::nullopt, traced);
  ASSERT_EQ(r.outcome, Outcome::Engaged);
  ASSERT_EQ(r.phases.size(), static_cast<size_t>(kPhaseCount));
  double sum = 0;
  for (int i = 0; i < kPhaseCount; ++i) {
    EXPECT_EQ(r.phases[i].phase, static_cast<Phase>(i));
    EXPECT_GT(r.phases[i].end_s, r.phases[i].start_s) << name_of(r.phases[i].phase);
    if (i > 0) {
      EXPECT_EQ(r.phases[i].start_s, r.phases[i - 1].end_s);
    }
    sum += r.phases[i].end_s - r.phases[i].start_s;
  }
  EXPECT_DOUBLE_EQ(r.phases.front().start_s, 0.0);
  EXPECT_NEAR(sum, r.total_time_s.value(), 1e-12);
  // Each boundary is an event: the trace's phase changes only at a recorded boundary.
  for (size_t i = 1; i < r.trace.size(); ++i) {
    if (r.trace[i].phase == r.trace[i - 1].phase) continue;
    const auto& rec = r.phases[static_cast<int>(r.trace[i].phase)];
    EXPECT_LE(r.trace[i - 1].t_s, rec.start_s);
    EXPECT_GE(r.trace[i].t_s, rec.start_s);
  }
  expect_finite_trace(r);
}

TEST(Engagement, ContinuingFromThePrefixEqualsAWholeRun) {
  const Case c = default_case();
  const auto drag = make_shift_drag(c);
  EngagementSimulator sim(c, *drag);
  const auto prefix = sim.run_to_indexing();
  for (double psi0 : {0.0, 0.01, -0.02, 0.05}) {
    const EngagementResult continued = sim.finish(*prefix, psi0);
    const EngagementResult whole = sim.simulate(psi0);
    EXPECT_EQ(continued.outcome, whole.outcome);
    EXPECT_DOUBLE_EQ(continued.total_time_s.value(), whole.total_time_s.value()) << psi0;
    EXPECT_EQ(continued.solver.steps, whole.solver.steps);
  }
}

TEST(Engagement, PressureTraceShowsTheDoubleBump) {
  // A flank contact makes the second bump: the sleeve stops on the gear chamfer and P1 rises.
  const Case c = default_case();
  SimulationOptions traced;
  traced.record_trace = true;
  const EngagementResult r = run(c, alignment_for(c, -0.02), traced);
  ASSERT_EQ(r.outcome, Outcome::Engaged);
  ASSERT_EQ(r.indexing_case, IndexingCase::PositiveFlank);
  // Rise 1: P1 jumps when the sleeve stops at cone contact. Rise 2: after the dip of the
  // unblocking and free travel, P1 rises again on the gear chamfer.
  const double contact = r.phases[1].end_s;
  double before = 0, after = 0, dip = 1e300, second = 0;
  for (const auto& s : r.trace) {
    if (s.t_s < contact) before = s.p1_pa;
    if (s.t_s > contact && s.t_s < contact + 1e-3) after = std::max(after, s.p1_pa);
    if (s.phase == Phase::SecondFreeTravel) dip = std::min(dip, s.p1_pa);
    if (s.phase == Phase::GearIndexing) second = std::max(second, s.p1_pa);
  }
  EXPECT_GT(after - before, 0.5e6) << "first rise at cone contact";
  EXPECT_GT(second - dip, 0.3e6) << "second rise at the gear chamfer";
  EXPECT_GT(r.second_bump_ratio, 0.5);
}

// ---- indexing cases (model.md 5.2) --------------------------------------------------------

bool has_impact(const EngagementResult& r, const std::string& what) {
  for (const auto& i : r.impacts)
    if (i.what.find(what) != std::string::npos) return true;
  return false;
}

TEST(Indexing, EachCaseIsReachedByItsAlignment) {
  const Case c = default_case();
  SimulationOptions traced;
  traced.record_trace = true;
  // T_D = -2 N m here (it opposes the negative initial slip), so the flank with d = sgn(e) < 0
  // turns the gear with the drag: the positive flank.
  const EngagementResult ideal = run(c, std::nullopt, traced);
  const EngagementResult positive = run(c, alignment_for(c, -0.02), traced);
  const EngagementResult negative = run(c, alignment_for(c, +0.02), traced);
  const EngagementResult tip = run(c, alignment_for(c, 0.0), traced);
  EXPECT_EQ(ideal.indexing_case, IndexingCase::IdealGap);
  EXPECT_EQ(positive.indexing_case, IndexingCase::PositiveFlank);
  EXPECT_EQ(negative.indexing_case, IndexingCase::NegativeFlank);
  EXPECT_EQ(tip.indexing_case, IndexingCase::TipOnTip);
  for (const auto* r : {&ideal, &positive, &negative, &tip}) {
    EXPECT_EQ(r->outcome, Outcome::Engaged) << name_of(r->indexing_case) << ": " << r->cause;
    expect_finite_trace(*r);
  }
  // Ideal gap: the sleeve passes straight, no chamfer contact; the others touch a flank.
  EXPECT_FALSE(has_impact(ideal, "flank"));
  EXPECT_TRUE(has_impact(positive, "flank"));
  EXPECT_TRUE(has_impact(negative, "flank"));
  EXPECT_TRUE(has_impact(tip, "tip on tip"));
  const double ideal_index = phase_length(ideal, Phase::GearIndexing);
  for (const auto* r : {&positive, &negative, &tip}) EXPECT_GT(phase_length(*r, Phase::GearIndexing), ideal_index);
  // On a flank the chamfer turns the gear in d = sgn(e): with the drag on the positive flank,
  // against it on the negative one.
  auto chamfer_sign = [](const EngagementResult& r) {
    double sum = 0;
    for (const auto& s : r.trace)
      if (s.phase == Phase::GearIndexing) sum += s.chamfer_torque_nm;
    return sum;
  };
  EXPECT_LT(chamfer_sign(positive), 0.0); // d = -1, with T_D < 0
  EXPECT_GT(chamfer_sign(negative), 0.0); // d = +1, against T_D < 0
  // Tip on tip: the sleeve stands still on the land for a while.
  int stalled = 0;
  for (const auto& s : tip.trace)
    if (s.phase == Phase::GearIndexing && s.v_m_s == 0.0) ++stalled;
  EXPECT_GT(stalled, 3);
}

// ---- outcomes (model.md 5.4) ------------------------------------------------------------------

struct FailureCase {
  std::string name;
  std::vector<std::string> sets;
  double psi_at_xh; // NaN: default alignment
  Outcome outcome;
  Phase phase;
};

void PrintTo(const FailureCase& f, std::ostream* os) { *os << f.name; }

class Outcomes : public ::testing::TestWithParam<FailureCase> {};

TEST_P(Outcomes, ConstructedCaseProducesItsOutcome) {
  const FailureCase& f = GetParam();
  const Case c = default_case(f.sets);
  SimulationOptions traced;
  traced.record_trace = true;
  const std::optional<double> alignment = std::isnan(f.psi_at_xh) ? std::nullopt : std::optional(alignment_for(c, f.psi_at_xh));
  const EngagementResult r = run(c, alignment, traced);
  EXPECT_EQ(r.outcome, f.outcome) << name_of(r.outcome) << ": " << r.cause;
  EXPECT_EQ(r.final_phase, f.phase) << name_of(r.final_phase);
  EXPECT_TRUE(std::isfinite(r.end_time_s));
  if (f.outcome != Outcome::Engaged) {
    EXPECT_FALSE(r.cause.empty());
    EXPECT_FALSE(given(r.total_time_s));
  }
  // Failures decided by an inequality say how far it is from holding; a timeout has none.
  if (f.outcome == Outcome::Engaged || f.outcome == Outcome::Timeout) {
    EXPECT_FALSE(given(r.failure_margin));
  } else {
    ASSERT_TRUE(given(r.failure_margin)) << f.name;
    EXPECT_LT(r.failure_margin, 0) << f.name;
  }
  if (f.outcome == Outcome::NoBreakaway) { // (P_IN A_S - F_d0 - F_c) / (F_d0 + F_c), by hand: (53.1 - 60) / 60
    const double need = c.detent.force_n + c.losses.coulomb_force_n;
    EXPECT_NEAR(r.failure_margin.value(), (c.actuator.hydraulic_force_limit_n() - need) / need, 1e-12);
    EXPECT_NEAR(r.failure_margin.value(), -0.115, 0.01);
  }
  if (f.outcome != Outcome::NoBreakaway) expect_finite_trace(r);
}

INSTANTIATE_TEST_SUITE_P(
    Engagement, Outcomes,
    ::testing::Values(
        FailureCase{"nominal_engages", {}, kNotGiven, Outcome::Engaged, Phase::FinalTravel},
        // 3 bar x 177 mm^2 = 53 N <= F_d0 + F_c = 60 N.
        FailureCase{"no_breakaway", {"actuator.supply_pressure_bar=3"}, kNotGiven, Outcome::NoBreakaway, Phase::PressureBuildUp},
        // 45 deg, frictionless chamfer: Pi_I = 1 x 60 / 47.5 = 1.26 > Pi_C = 0.82.
        FailureCase{"early_unblocking", {"chamfer.angle_deg=45", "chamfer.friction=0"}, kNotGiven, Outcome::EarlyUnblocking, Phase::Synchronisation},
        // 20 N m of drag against T_C,max = 13.8 N m.
        FailureCase{"no_synchronisation", {"drag.constant_nm=20"}, kNotGiven, Outcome::NoSynchronisation, Phase::Synchronisation},
        // 10 N m < T_C,max but >= k R_I (P_IN A_S - F_c) = 9.3 N m.
        FailureCase{"block_out", {"drag.constant_nm=10"}, kNotGiven, Outcome::BlockOut, Phase::RingUnblocking},
        // A wide, sticky tip land holds the gear against a small drag.
        FailureCase{"tip_stall", {"chamfer.friction=0.5", "chamfer.tip_land_half_width_mm=1.0", "drag.constant_nm=0.5"}, 0.0,
                    Outcome::TipStall, Phase::GearIndexing},
        FailureCase{"timeout", {"solver.max_time_s=0.05"}, kNotGiven, Outcome::Timeout, Phase::Synchronisation}),
    [](const auto& info) { return info.param.name; });

} // namespace
} // namespace syncopt::model

namespace syncopt::model {
namespace {

// Every failure is an outcome: 300 random designs, gears, speeds and oil temperatures across and
// beyond the bounds, each simulated; none may crash, return NaN or leave its outcome unnamed.
TEST(Robustness, RandomDesignsAlwaysEndInANamedOutcome) {
  const cases::CaseSet set = cases::load_case_file(test::bundled_case("dct6.toml"));
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int engaged = 0, failed = 0;
  for (int i = 0; i < 300; ++i) {
    Case c = set.gears[i % 6];
    c.cone.angle_rad = (4 + 10 * u(rng)) * kPi / 180;
    c.cone.mean_radius_m = (0.030 + 0.040 * u(rng));
    c.cone.count = 1 + static_cast<int>(3 * u(rng));
    c.chamfer.angle_rad = (45 + 35 * u(rng)) * kPi / 180;
    c.chamfer.pitch_radius_m = c.cone.mean_radius_m * (1.0 + 0.4 * u(rng));
    c.operating.engine_speed_rad_s = (1000 + 5000 * u(rng)) * 2 * kPi / 60;
    c.oil.temperature_k = (-30 + 110 * u(rng)) + kCelsiusToKelvin;
    c.solver.max_time_s = 0.6;
    const auto drag = make_shift_drag(c);
    const EngagementResult r = EngagementSimulator(c, *drag).simulate(2 * kPi * u(rng));
    ASSERT_TRUE(std::isfinite(r.end_time_s)) << i;
    ASSERT_FALSE(r.phases.empty()) << i;
    if (r.outcome == Outcome::Engaged) {
      ++engaged;
      ASSERT_TRUE(std::isfinite(r.total_time_s.value())) << i;
      ASSERT_NEAR(r.phases.back().end_s, r.total_time_s.value(), 1e-12) << i;
    } else {
      ++failed;
      ASSERT_FALSE(r.cause.empty()) << i << " " << name_of(r.outcome);
      ASSERT_NE(r.outcome, Outcome::SolverFailure) << i << ": " << r.cause;
    }
    ASSERT_TRUE(std::isfinite(r.friction_work_j) && std::isfinite(r.peak_p1_pa)) << i;
  }
  // The draw covers both: warm designs that engage and cold or weak ones that fail.
  EXPECT_GT(engaged, 30);
  EXPECT_GT(failed, 30);
}


// ---- a sleeve crossing from its other side's engaged position (model.md (M47)) ----------------

// The default case started 8 mm before neutral, at the other side's engaged position (this side's
// own travel is 8.4 mm).
Case crossing(Case c) {
  c.sleeve.start_travel_m = -c.sleeve.cone_contact_travel_m - 6.0e-3;
  return c;
}

// Held supply force, no losses, a film too thin to act: the sleeve and ring under one constant force.
Case frictionless(Case c) {
  c.losses.coulomb_force_n = 0;
  c.losses.viscous_coefficient_ns_m = 0;
  c.cone.land_semi_width_m = 1e-6; // (M12) goes with b^3: 1e-9 of the case's film force
  return c;
}

double cone_contact_energy_j(const EngagementResult& r) {
  for (const ImpactRecord& i : r.impacts)
    if (i.what == "cone contact") return i.energy_loss_j;
  return kNotGiven;
}

TEST(EngagementCrossing, HeldForceFreeTravelIsConstantAcceleration) {
  Case c = crossing(frictionless(default_case()));
  c.detent.force_n = 0;
  SimulationOptions held;
  held.hold_supply_force = true;
  const EngagementResult r = run(c, std::nullopt, held);
  ASSERT_EQ(r.outcome, Outcome::Engaged) << r.cause;
  const double f = c.actuator.hydraulic_force_limit_n();
  const double m = c.sleeve.mass_kg + c.ring.mass_kg;
  const double travel = c.sleeve.cone_contact_travel_m - c.sleeve.start_travel_m;
  // x = F t^2 / (2 m) from rest: only the solver's error remains (0.1 %).
  const double expected_s = std::sqrt(2.0 * m * travel / f);
  EXPECT_NEAR(phase_length(r, Phase::FirstFreeTravel), expected_s, 1e-3 * expected_s);
  EXPECT_NEAR(cone_contact_energy_j(r), f * travel, 1e-3 * f * travel);
}

TEST(EngagementCrossing, TheDetentDoesNoNetWorkAcrossNeutral) {
  SimulationOptions held;
  held.hold_supply_force = true;
  const Case neutral = frictionless(default_case());
  const Case across = crossing(neutral);
  const double f = neutral.actuator.hydraulic_force_limit_n();
  const double detent_work_j = 0.5 * neutral.detent.force_n * neutral.detent.travel_m; // the triangle of (M10)
  ASSERT_GT(detent_work_j, 0.0);
  // From neutral the detent takes its triangle; across neutral the groove gives it back first.
  const EngagementResult from_neutral = run(neutral, std::nullopt, held);
  const EngagementResult from_other_side = run(across, std::nullopt, held);
  ASSERT_EQ(from_neutral.outcome, Outcome::Engaged) << from_neutral.cause;
  ASSERT_EQ(from_other_side.outcome, Outcome::Engaged) << from_other_side.cause;
  const double neutral_j = f * neutral.sleeve.cone_contact_travel_m - detent_work_j;
  const double across_j = f * (across.sleeve.cone_contact_travel_m - across.sleeve.start_travel_m);
  EXPECT_NEAR(cone_contact_energy_j(from_neutral), neutral_j, 1e-3 * neutral_j);
  EXPECT_NEAR(cone_contact_energy_j(from_other_side), across_j, 1e-3 * across_j);
}

TEST(EngagementCrossing, BreakawayAtTheOtherSideNeedsOnlyTheLosses) {
  // At the other side's engaged position no detent holds the sleeve, and phase 0's chambers do
  // not depend on where the stroke starts (P2 stays at the exhaust, V1 = V0): phase 0 is that of
  // a start at neutral without a detent.
  Case no_detent = default_case();
  no_detent.detent.force_n = 0;
  const EngagementResult reference = run(no_detent);
  const EngagementResult across = run(crossing(default_case()));
  const EngagementResult neutral = run(default_case());
  ASSERT_EQ(across.outcome, Outcome::Engaged) << across.cause;
  const double t0 = phase_length(across, Phase::PressureBuildUp);
  EXPECT_NEAR(t0, phase_length(reference, Phase::PressureBuildUp), 1e-4 * t0); // the solver's error (its tolerances scale with the detent)
  EXPECT_LT(t0, phase_length(neutral, Phase::PressureBuildUp));
  // The longer stroke is paid for in phase 1, and the engagement as a whole is later.
  EXPECT_GT(phase_length(across, Phase::FirstFreeTravel), phase_length(neutral, Phase::FirstFreeTravel));
  EXPECT_GT(across.total_time_s.value(), neutral.total_time_s.value());
}

TEST(EngagementCrossing, ASleeveStoppedInTheGrooveWaitsThereAndEngages) {
  // A detent nearly as strong as the supply: the sleeve, pushed off early by a force just above
  // its losses, reaches neutral before the pressure can carry it over and comes to rest in the groove.
  Case c = crossing(default_case());
  c.detent.force_n = 0.99 * c.actuator.hydraulic_force_limit_n() - c.losses.coulomb_force_n;
  c.detent.travel_m = 2e-3;
  SimulationOptions traced;
  traced.record_trace = true;
  const EngagementResult r = run(c, std::nullopt, traced);
  ASSERT_EQ(r.outcome, Outcome::Engaged) << r.cause;
  ASSERT_EQ(r.phases.size(), static_cast<size_t>(kPhaseCount)); // the rest belongs to phase 1
  int at_rest = 0;
  for (const TraceSample& s : r.trace)
    if (s.phase == Phase::FirstFreeTravel && s.v_m_s == 0.0) {
      ++at_rest;
      EXPECT_GT(s.x_m, 0.0);
      EXPECT_LT(s.x_m, c.detent.travel_m);
      // Held while the force is below the detent's at that travel and the losses.
      EXPECT_LE(s.sleeve_force_n, laws::detent_force_n(c.detent, s.x_m) + c.losses.coulomb_force_n + 1e-6);
    }
  EXPECT_GT(at_rest, 0);
  expect_finite_trace(r);
}

TEST(EngagementCrossing, AStartInsideTheGrooveIsRefused) {
  Case c = default_case();
  c.sleeve.start_travel_m = -0.5 * c.detent.travel_m;
  const auto drag = make_shift_drag(c);
  EXPECT_THROW(EngagementSimulator(c, *drag), std::invalid_argument);
  c.sleeve.start_travel_m = 1e-3;
  EXPECT_THROW(EngagementSimulator(c, *drag), std::invalid_argument);
}

} // namespace
} // namespace syncopt::model
