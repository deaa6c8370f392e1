// Issue 22, item 3: the failing tooth alignments as bands of the pitch, against a brute-force
// scan; the engagement condition continuous where a band starts to count; Ipopt from the case
// design over dct6's 36-point envelope, agreeing with NLopt.

#include <gtest/gtest.h>

#include <cmath>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/constraints/alignment_bands.hpp"
#include "syncopt/constraints/assessment.hpp"
#include "syncopt/design/synchroniser_problem.hpp"
#include "syncopt/model/drag_torque.hpp"
#include "syncopt/optim/solve.hpp"
#include "syncopt/tests/support/run_cli.hpp"

namespace syncopt::design {
namespace {

model::Case dct6_gear(int gear, const std::vector<std::string>& overrides = {}) {
  return cases::load_case_file(test::bundled_case("dct6.toml"), overrides).gear(gear);
}

// Gear 4's design shift stalls on the tip land in one narrow band (a sleeve pushed back up the
// flank): the bisected band against 2,000 alignments simulated one by one, within one step of
// that scan.
TEST(AlignmentBands, AgreeWithABruteForceScanOfThePitch) {
  const model::Case c = dct6_gear(4);
  const auto drag = model::make_shift_drag(c);
  model::EngagementSimulator sim(c, *drag);
  const auto prefix = sim.run_to_indexing();
  const double pitch = 2 * model::kPi / c.chamfer.teeth;
  constexpr int kScan = 2000;
  int failing = 0;
  double first = INFINITY, last = -INFINITY;
  for (int k = 0; k < kScan; ++k) {
    const double psi = (k + 0.5) * pitch / kScan;
    if (model::EngagementSimulator(c, *drag).simulate(psi).outcome == model::Outcome::Engaged) continue;
    ++failing;
    first = std::min(first, psi);
    last = std::max(last, psi);
  }
  ASSERT_GT(failing, 0);
  const constraints::AlignmentBands bands = constraints::failing_bands(sim, *prefix, pitch, 240);
  ASSERT_EQ(bands.bands.size(), 1u);
  const constraints::AlignmentBand& b = bands.bands.front();
  EXPECT_EQ(b.outcome, model::Outcome::TipStall);
  const double step = pitch / kScan;
  EXPECT_NEAR(bands.failing_fraction(), static_cast<double>(failing) / kScan, 1.0 / kScan);
  EXPECT_NEAR(b.from_rad, first, step);
  EXPECT_NEAR(b.to_rad, last, step);
  EXPECT_GT(bands.failing_fraction(), 0.005); // about three tip-land widths: 0.6 % of the pitch
  EXPECT_LT(bands.failing_fraction(), 0.008);
  // From one failing alignment, the same band; the times beside it are engagements there.
  const constraints::AlignmentBand around = constraints::band_around(sim, *prefix, 0.5 * (first + last), model::Outcome::TipStall, pitch / 4);
  EXPECT_NEAR(around.from_rad, b.from_rad, 1e-6);
  EXPECT_NEAR(around.to_rad, b.to_rad, 1e-6);
  ASSERT_TRUE(around.time_before_s && around.time_after_s);
  // Just outside the bisection's last bracket (1e-7 of at most a quarter pitch, the edge at its
  // middle): 1e-10 rad was inside it, and passed only while the edge lay in its left half.
  const auto beside = sim.finish(*prefix, around.to_rad + 1e-7 * pitch / 4);
  ASSERT_EQ(beside.outcome, model::Outcome::Engaged);
  EXPECT_NEAR(*around.time_after_s, *beside.total_time_s, 1e-3 * *beside.total_time_s);
  EXPECT_DOUBLE_EQ(*around.time_inside_s(around.from_rad), *around.time_before_s);
  EXPECT_DOUBLE_EQ(*around.time_inside_s(around.to_rad), *around.time_after_s);
}

TEST(AlignmentBands, EveryAlignmentFailingIsOneBandOfThePitch) {
  // Without breakaway force the shift fails before the teeth meet, at every alignment.
  const model::Case c = dct6_gear(4, {"actuator.supply_pressure_bar=0.5"});
  const auto drag = model::make_shift_drag(c);
  model::EngagementSimulator sim(c, *drag);
  const auto prefix = sim.run_to_indexing();
  const constraints::AlignmentBands bands = constraints::failing_bands(sim, *prefix, 2 * model::kPi / c.chamfer.teeth, 16);
  ASSERT_EQ(bands.bands.size(), 1u);
  EXPECT_DOUBLE_EQ(bands.failing_fraction(), 1.0);
}

// The condition where failures are not allowed: minus the band's share of the pitch, the same
// share as the scan's, and continuous: a hundredth of a degree of chamfer moves it a little.
TEST(DesignEvaluator, AFailingBandIsAContinuousMargin) {
  const model::Case strict = dct6_gear(6, {"constraints.max_failing_alignments_pct=0"});
  const DesignEvaluator evaluator(strict, Objective::Design, 8);
  const PointResult at_case = evaluator.evaluate(strict).points.front();
  ASSERT_EQ(at_case.failed_alignments, 1) << "gear 6's pitch 3/8 lies in its tip-stall band";
  const constraints::AlignmentCoverage cov = constraints::alignment_coverage(strict);
  ASSERT_EQ(cov.bands.bands.size(), 1u);
  EXPECT_NEAR(at_case.margin(), -cov.bands.failing_fraction(), 1e-6);
  EXPECT_FALSE(cov.acceptable());
  model::Case moved = strict;
  moved.chamfer.angle_rad += 0.01 * model::kPi / 180;
  const PointResult nearby = evaluator.evaluate(moved).points.front();
  ASSERT_EQ(nearby.failed_alignments, 1);
  EXPECT_NEAR(nearby.margin(), at_case.margin(), 2e-4);
  // Allowed (the default 1 %), the band costs nothing and the sample inside it is timed from
  // beside it: the time is the mean of all eight.
  const model::Case allowed = dct6_gear(6);
  const PointResult tolerated = DesignEvaluator(allowed, Objective::Design, 8).evaluate(allowed).points.front();
  EXPECT_EQ(tolerated.bridged_alignments, 1);
  EXPECT_GT(tolerated.margin(), 0);
  EXPECT_TRUE(constraints::alignment_coverage(allowed).acceptable());
}

TEST(Envelope, EngagementConditionOfEachFailure) {
  PointResult r;
  r.point.time_limit_s = 0.4;
  r.slowest_s = 0.3;
  r.engaged_alignments = 1;
  r.failed_alignments = 1;
  r.bridged_alignments = 1;
  r.allowed_failing_fraction = 0.01;
  r.failing_fraction = 0.006; // allowed: the time decides
  EXPECT_DOUBLE_EQ(r.margin(), 0.25);
  r.failing_fraction = 0.21; // beyond: the excess over what is allowed, of what could fail
  EXPECT_DOUBLE_EQ(r.margin(), -0.2 / 0.99);
  r.early_failure_depth = 0.1; // before the teeth meet: half a step and half the shortfall
  EXPECT_DOUBLE_EQ(r.margin(), -0.55);
}

// Issue 22 item 3's test: Ipopt started from dct6's 4th-gear design reaches a feasible design
// over the 36-point envelope (the case's mean objective) and agrees with NLopt within 0.5 %.
TEST(RobustGear4Envelope, IpoptReachesFeasibilityFromTheCaseDesignAndAgreesWithNlopt) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "two 36-point envelope optimisations (about 90 s in release) under ASan; the same code runs in RobustGear4";
#endif
  const model::Case c = dct6_gear(4);
  SynchroniserProblem problem(c, c.cone.count, Objective::Mean);
  ASSERT_EQ(problem.evaluator().points().size(), 36u);
  optim::SolverOptions o;
  o.threads = 2;
  o.backend = optim::Backend::Ipopt;
  const optim::SolveResult ipopt = optim::solve(problem, o);
  o.backend = optim::Backend::NLopt;
  const optim::SolveResult nlopt = optim::solve(problem, o);
  ASSERT_TRUE(ipopt.feasible) << ipopt.message;
  ASSERT_TRUE(nlopt.feasible) << nlopt.message;
  const DesignEvaluation at_ipopt = problem.evaluator().evaluate(problem.design(ipopt.x));
  const DesignEvaluation at_nlopt = problem.evaluator().evaluate(problem.design(nlopt.x));
  EXPECT_TRUE(problem.evaluator().recheck(at_ipopt).feasible);
  EXPECT_NEAR(at_ipopt.objective_s, at_nlopt.objective_s, 5e-3 * at_nlopt.objective_s);
}

} // namespace
} // namespace syncopt::design
