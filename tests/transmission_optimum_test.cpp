// The transmission's joint design problem (docs/model.md section 17): its variables follow the
// sleeves, a side is evaluated only when its own variables change, independent sides give the
// sides' own optima, and a shared pitch diameter under one side's package costs the other.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/design/gear_optimum.hpp"
#include "syncopt/design/transmission_problem.hpp"
#include "syncopt/optim/solve.hpp"
#include "syncopt/tests/support/run_cli.hpp"

namespace syncopt {
namespace {

design::TransmissionSideSpec side(const cases::CaseSet& set, int gear, double weight, std::string sleeve) {
  design::TransmissionSideSpec s;
  s.scoped = set.gear(gear);
  s.cone_count = s.scoped.cone.count;
  s.weight = weight;
  s.sleeve = std::move(sleeve);
  return s;
}

// Two sides of one sleeve share one pitch-diameter variable; a sleeve of one side and a gear
// without one keep their own. A finite difference in one side's variable evaluates that side only.
TEST(TransmissionProblem, ItsVariablesFollowTheSleevesAndOnlyChangedSidesAreEvaluated) {
  const cases::CaseSet set = cases::load_case_file(test::bundled_case("dct6.toml"));
  design::TransmissionProblem p({side(set, 2, 0.5, "S24"), side(set, 4, 0.3, "S24"), side(set, 5, 0.2, "")}, design::Objective::Design, 2);
  ASSERT_EQ(p.variables().size(), 4u + 3u + 4u) << "gear 2 four, gear 4 three (the pitch is S24's), gear 5 four";
  EXPECT_EQ(p.index_of(0, model::DesignVariable::ChamferRadius), p.index_of(1, model::DesignVariable::ChamferRadius));
  EXPECT_NE(p.index_of(0, model::DesignVariable::ChamferRadius), p.index_of(2, model::DesignVariable::ChamferRadius));
  EXPECT_EQ(p.variables()[static_cast<std::size_t>(p.index_of(0, model::DesignVariable::ChamferRadius))].name, "S24.chamfer_pitch_diameter_mm");
  std::vector<double> x = p.start();
  const optim::PointValues v = p.evaluate(x);
  EXPECT_EQ(p.side_evaluations(), 3);
  double objective = 0;
  for (std::size_t k = 0; k < 3; ++k) objective += p.weight(k) * p.side(k).evaluator().evaluate(p.side_design(k, x)).objective_s;
  EXPECT_NEAR(v.objective, objective, 1e-12) << "(M46)";
  x[static_cast<std::size_t>(p.index_of(2, model::DesignVariable::ConeAngle))] += 0.01;
  p.evaluate(x);
  EXPECT_EQ(p.side_evaluations(), 4) << "gear 5's variable moved: gear 5 alone is evaluated";
  x[static_cast<std::size_t>(p.index_of(0, model::DesignVariable::ChamferRadius))] -= 0.5;
  p.evaluate(x);
  EXPECT_EQ(p.side_evaluations(), 6) << "S24's pitch moved: both its sides";
  EXPECT_EQ(p.side_evaluations_without_structure(), 9);
  EXPECT_GT(p.engagements(), 0);
  // A closed-form condition's gradient lands on its side's variables only.
  std::vector<double> grad;
  const std::vector<std::string> names = p.constraint_names();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == "gear4.package_outer_radius") {
      ASSERT_TRUE(p.constraint_gradient(static_cast<int>(i), x, grad));
      for (std::size_t j = 0; j < grad.size(); ++j)
        if (static_cast<int>(j) != p.index_of(1, model::DesignVariable::ChamferRadius)) {
          EXPECT_EQ(grad[j], 0.0) << p.variables()[j].name;
        }
      EXPECT_LT(grad[static_cast<std::size_t>(p.index_of(1, model::DesignVariable::ChamferRadius))], 0) << "a larger spline leaves less room";
    }
}

// Independent sides (no variable shared): the joint optimum is the weighted sum of the sides'
// own optima, to the solvers' tolerance (0.5 %), with NLopt and with Ipopt.
TEST(TransmissionProblem, IndependentSidesGiveTheirOwnOptima) {
  const cases::CaseSet set = cases::load_case_file(test::bundled_case("dct6.toml"));
  const std::vector<design::TransmissionSideSpec> specs = {side(set, 5, 0.6, ""), side(set, 6, 0.4, "")};
  for (optim::Backend b : {optim::Backend::NLopt, optim::Backend::Ipopt}) {
    optim::SolverOptions so;
    so.backend = b;
    so.max_evaluations = 600;
    double alone = 0;
    for (const design::TransmissionSideSpec& s : specs) {
      optim::SolverOptions one = so;
      one.max_evaluations = 300;
      const design::GearOptimum g = design::optimise_gear(s.scoped, b, one, {s.cone_count}, design::Objective::Design, 2);
      ASSERT_TRUE(g.recheck_feasible) << "gear " << s.scoped.gear.number;
      alone += s.weight * g.result.values.objective;
    }
    design::TransmissionProblem joint(specs, design::Objective::Design, 2);
    const optim::SolveResult r = optim::solve(joint, so);
    ASSERT_TRUE(r.feasible) << optim::name_of(b) << ": " << r.message;
    EXPECT_NEAR(r.values.objective, alone, 0.005 * alone) << optim::name_of(b);
  }
}

// S24's sides share the spline: alone, gear 2 sits at its package limit (120.6 mm) and gear 4
// wants 125.1 mm, beyond gear 2's room. Jointly the pitch diameter must fit gear 2's package, so
// the joint optimum is feasible for both, costs a positive time over the sides alone, and NLopt
// and Ipopt agree within 1 %.
TEST(TransmissionProblem, ASharedSplineUnderOneSidesPackageCostsTheOther) {
  const cases::CaseSet set = cases::load_case_file(test::bundled_case("dct6.toml"));
  const std::vector<design::TransmissionSideSpec> specs = {side(set, 2, 0.5, "S24"), side(set, 4, 0.5, "S24")};
  double alone = 0;
  std::vector<double> pitch_alone;
  for (const design::TransmissionSideSpec& s : specs) {
    optim::SolverOptions one;
    one.max_evaluations = 300;
    const design::GearOptimum g = design::optimise_gear(s.scoped, optim::Backend::NLopt, one, {s.cone_count}, design::Objective::Design, 2);
    ASSERT_TRUE(g.recheck_feasible);
    alone += s.weight * g.result.values.objective;
    pitch_alone.push_back(g.result.x.at(model::index_of(model::DesignVariable::ChamferRadius)));
  }
  ASSERT_LT(pitch_alone[0], pitch_alone[1] - 1) << "alone, gear 4 wants the larger spline";
  std::vector<double> joint;
  for (optim::Backend b : {optim::Backend::NLopt, optim::Backend::Ipopt}) {
    design::TransmissionProblem p(specs, design::Objective::Design, 2);
    optim::SolverOptions so;
    so.backend = b;
    so.max_evaluations = 600;
    const optim::SolveResult r = optim::solve(p, so);
    ASSERT_TRUE(r.feasible) << optim::name_of(b) << ": " << r.message;
    const double pitch = r.x.at(static_cast<std::size_t>(p.index_of(0, model::DesignVariable::ChamferRadius)));
    EXPECT_LE(pitch, pitch_alone[0] + 0.05) << optim::name_of(b) << ": the spline fits gear 2's package";
    EXPECT_GT(r.values.objective, alone) << optim::name_of(b) << ": sharing costs gear 4";
    joint.push_back(r.values.objective);
  }
  EXPECT_NEAR(joint[0], joint[1], 0.01 * std::min(joint[0], joint[1])) << "NLopt and Ipopt within 1 %";
}

} // namespace
} // namespace syncopt
