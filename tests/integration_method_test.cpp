// The integration methods of solver.method against the reference (CVODE's BDF at rtol 1e-10),
// and the accuracy a loose tolerance keeps (issue 24): the phase ends, in every indexing case
// and in a failure.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/model/drag_torque.hpp"
#include "syncopt/model/engagement.hpp"
#include "syncopt/tests/support/run_cli.hpp"

namespace syncopt::model {
namespace {

Case paper_case(const std::vector<std::string>& sets = {}) {
  return cases::load_case_file(test::bundled_case("paper_4th_gear.toml"), sets).gears.front();
}

EngagementResult run(Case c, IntegrationMethod method, double rtol, std::optional<double> alignment = std::nullopt) {
  c.solver.method = method;
  c.solver.relative_tolerance = rtol;
  c.solver.max_steps = 2000000;
  const auto drag = make_shift_drag(c);
  return EngagementSimulator(c, *drag).simulate(alignment);
}

// The largest |phase end - reference| / reference phase end: the benchmarks' max_rel_error.
double largest_relative_error(const EngagementResult& r, const EngagementResult& ref) {
  EXPECT_EQ(r.outcome, ref.outcome) << r.cause;
  EXPECT_EQ(r.phases.size(), ref.phases.size());
  double worst = 0;
  for (std::size_t i = 0; i < std::min(r.phases.size(), ref.phases.size()); ++i)
    if (ref.phases[i].end_s > 0)
      worst = std::max(worst, std::abs(r.phases[i].end_s - ref.phases[i].end_s) / ref.phases[i].end_s);
  return worst;
}

// Alignments that reach each indexing case in the paper case (engagement_test's offsets about
// the ideal gap's psi_0): ideal gap, both flanks and tip on tip.
std::vector<std::optional<double>> alignments(const Case& c) {
  const double ideal = run(c, IntegrationMethod::Bdf, 1e-6).alignment_rad.value();
  std::vector<std::optional<double>> out{std::nullopt};
  for (double psi_at_xh : {-0.02, 0.02, 0.0}) out.push_back(psi_at_xh - kPi / c.chamfer.teeth + ideal);
  return out;
}

TEST(IntegrationMethods, EveryMethodMatchesTheBdfReferenceInEveryIndexingCase) {
  const Case c = paper_case();
  for (const std::optional<double>& psi0 : alignments(c)) {
    const EngagementResult reference = run(c, IntegrationMethod::Bdf, 1e-10, psi0);
    ASSERT_EQ(reference.outcome, Outcome::Engaged) << reference.cause;
    for (std::size_t m = 0; m < enum_names(IntegrationMethod{}).size(); ++m) {
      const auto method = static_cast<IntegrationMethod>(m);
      const EngagementResult r = run(c, method, 1e-6, psi0);
      // 1e-6 asks for about 1e-6 locally; 2e-5 allows for the build-up over ~600 steps and the
      // event locations, and is still 50 times tighter than the 1e-3 that tells a wrong event.
      EXPECT_LT(largest_relative_error(r, reference), 2e-5) << name_of(method) << ", " << name_of(reference.indexing_case);
      EXPECT_EQ(r.indexing_case, reference.indexing_case) << name_of(method);
      EXPECT_NEAR(r.friction_work_j, reference.friction_work_j, 1e-4 * reference.friction_work_j) << name_of(method);
    }
  }
}

TEST(IntegrationMethods, EveryMethodReportsTheSameFailure) {
  // A constant 10 N m of drag synchronises (in 268 ms) but then holds the ring against the
  // chamfer's 9.3 N m: a block-out at the end of synchronisation.
  const Case c = paper_case({"drag.model=constant", "operating.initial_slip_rad_s=-82.1", "drag.constant_nm=10"});
  const EngagementResult reference = run(c, IntegrationMethod::Bdf, 1e-10);
  ASSERT_EQ(reference.outcome, Outcome::BlockOut) << reference.cause;
  for (std::size_t m = 1; m < enum_names(IntegrationMethod{}).size(); ++m) {
    const auto method = static_cast<IntegrationMethod>(m);
    const EngagementResult r = run(c, method, 1e-6);
    EXPECT_EQ(r.outcome, reference.outcome) << name_of(method) << ": " << r.cause;
    EXPECT_EQ(r.final_phase, reference.final_phase) << name_of(method);
    EXPECT_LT(largest_relative_error(r, reference), 2e-5) << name_of(method);
  }
}

TEST(IntegrationMethods, LooseToleranceKeepsThePhaseEndsWithinTwiceItself) {
  // The chambers' absolute tolerance is scaled to the breakaway pressure, where phase 0 ends;
  // scaled to the supply (six times more) BDF's phase ends at rtol 1e-4 were 7.4e-4 out (phase
  // 0's 5.5e-4, phase 1's 3.8e-4 with phase 0 fixed alone).
  const Case c = paper_case();
  const EngagementResult reference = run(c, IntegrationMethod::Bdf, 1e-10);
  for (double rtol : {1e-4, 1e-5}) {
    EXPECT_LT(largest_relative_error(run(c, IntegrationMethod::Bdf, rtol), reference), 2 * rtol) << rtol;
  }
}

} // namespace
} // namespace syncopt::model
