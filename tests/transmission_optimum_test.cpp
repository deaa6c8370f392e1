// The transmission's joint design problem (docs/model.md section 17): its variables follow the
// sleeves, a side is evaluated only when its own variables change, independent sides give the
// sides' own optima, and a shared pitch diameter under one side's package costs the other.
#include <gtest/gtest.h>

#include <algorithm>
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

// The geometry alone (the actuator fixed, its bounds dropped) unless a test bounds it again.
design::TransmissionSideSpec side(const cases::CaseSet& set, int gear, double weight, std::string sleeve) {
  design::TransmissionSideSpec s;
  s.scoped = set.gear(gear);
  s.scoped.bounds.supply_pressure_min_pa.reset();
  s.scoped.bounds.supply_pressure_max_pa.reset();
  s.scoped.bounds.piston_diameter_min_m.reset();
  s.scoped.bounds.piston_diameter_max_m.reset();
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

// The actuator where the case bounds it (M48): one supply pressure per half, one piston per
// synchroniser, each within the bounds of every side sharing it; a side's design carries them; a
// half's supply moves that half's sides only; the cone pressure's gradient in them is (M41)'s
// own: p_C goes with P_IN and with D_S^2, so d margin / d P_IN = (m - 1) / P_IN and
// d margin / d D_S = 2 (m - 1) / D_S (margin m = 1 - p_C / p_C,max), to 1e-6.
TEST(TransmissionProblem, BoundedSuppliesAndPistonsAreOneVariablePerHalfAndPerSynchroniser) {
  const cases::CaseSet set = cases::load_case_file(test::bundled_case("dct6.toml"));
  std::vector<design::TransmissionSideSpec> specs = {side(set, 2, 0.3, "S24"), side(set, 4, 0.3, "S24"), side(set, 3, 0.2, "S13"),
                                                     side(set, 5, 0.2, "")};
  for (design::TransmissionSideSpec& s : specs) {
    s.scoped.bounds.supply_pressure_min_pa = 10e5;
    s.scoped.bounds.supply_pressure_max_pa = 30e5;
    s.scoped.bounds.piston_diameter_min_m = 12e-3;
    s.scoped.bounds.piston_diameter_max_m = 20e-3;
  }
  specs[1].scoped.bounds.supply_pressure_max_pa = 25e5; // gear 4's valve: the half's variable takes the tighter bound
  design::TransmissionProblem p(specs, design::Objective::Design, 2);
  const std::vector<optim::Variable> vars = p.variables();
  ASSERT_EQ(vars.size(), 4u + 3u + 4u + 4u + 2u + 3u) << "geometry 15; supplies IS1, IS2; pistons S24, S13, gear 5";
  const std::vector<int> actuator = p.actuator_variables();
  ASSERT_EQ(actuator.size(), 5u);
  auto index = [&](const std::string& name) {
    for (std::size_t i = 0; i < vars.size(); ++i)
      if (vars[i].name == name) return static_cast<int>(i);
    ADD_FAILURE() << name << " is not a variable";
    return -1;
  };
  const int is2 = index("input_shaft2.supply_pressure_bar"), is1 = index("input_shaft1.supply_pressure_bar");
  const int s24 = index("S24.piston_diameter_mm"), s13 = index("S13.piston_diameter_mm"), g5 = index("gear5.piston_diameter_mm");
  ASSERT_GE(std::min({is1, is2, s24, s13, g5}), 0);
  EXPECT_EQ(vars[static_cast<std::size_t>(is2)].upper, 25.0) << "within both of its sides' bounds";
  EXPECT_EQ(vars[static_cast<std::size_t>(is1)].upper, 30.0);
  EXPECT_EQ(vars[static_cast<std::size_t>(s24)].start, set.gear(2).actuator.piston_diameter_m * 1e3) << "starts at the case's value";

  std::vector<double> x = p.start();
  x[static_cast<std::size_t>(is2)] = 24.0;
  x[static_cast<std::size_t>(s24)] = 17.0;
  x[static_cast<std::size_t>(is1)] = 14.0;
  for (std::size_t k : {0u, 1u}) {
    EXPECT_DOUBLE_EQ(p.side_design(k, x).actuator.supply_pressure_pa, 24e5);
    EXPECT_DOUBLE_EQ(p.side_design(k, x).actuator.piston_diameter_m, 17e-3);
  }
  EXPECT_DOUBLE_EQ(p.side_design(3, x).actuator.supply_pressure_pa, 14e5) << "gear 5 is on IS1";
  EXPECT_DOUBLE_EQ(p.side_design(3, x).actuator.piston_diameter_m, set.gear(5).actuator.piston_diameter_m) << "its own piston, not S24's";

  // One computation: the joint objective is each side's evaluator on the case with these values.
  const optim::PointValues v = p.evaluate(x);
  double objective = 0;
  for (std::size_t k = 0; k < specs.size(); ++k) {
    model::Case c = p.side(k).design(p.side_x(k, x));
    c.actuator.supply_pressure_pa = k < 2 ? 24e5 : 14e5;
    if (k < 2) c.actuator.piston_diameter_m = 17e-3;
    objective += p.weight(k) * p.side(k).evaluator().evaluate(c).objective_s;
  }
  EXPECT_NEAR(v.objective, objective, 1e-12);
  const long before = p.side_evaluations();
  x[static_cast<std::size_t>(is2)] = 26.0;
  p.evaluate(x);
  EXPECT_EQ(p.side_evaluations(), before + 2) << "IS2's supply moved: gears 2 and 4 only";

  const std::vector<std::string> names = p.constraint_names();
  const auto at = std::find(names.begin(), names.end(), "gear2.cone_pressure");
  ASSERT_NE(at, names.end());
  const int i = static_cast<int>(at - names.begin());
  std::vector<double> grad;
  ASSERT_TRUE(p.constraint_gradient(i, x, grad));
  const double m = p.evaluate(x).constraints.at(static_cast<std::size_t>(i));
  EXPECT_NEAR(grad[static_cast<std::size_t>(is2)], (m - 1) / 26.0, 1e-6 * std::abs((m - 1) / 26.0)) << "(M41) in P_IN";
  EXPECT_NEAR(grad[static_cast<std::size_t>(s24)], 2 * (m - 1) / 17.0, 1e-6 * std::abs(2 * (m - 1) / 17.0)) << "(M41) in D_S^2";
  EXPECT_EQ(grad[static_cast<std::size_t>(is1)], 0.0) << "another half's supply";
}

// The worst shift over the transmission (M49): one epigraph variable t (ms, the last) above every
// side's points; each side's epigraph conditions are (t - T_p) / T_p,limit of its own points; the
// objective is t; moving t alone evaluates no side.
TEST(TransmissionProblem, TheWorstShiftIsOneEpigraphVariableAboveEverySidesPoints) {
  const cases::CaseSet set = cases::load_case_file(test::bundled_case("dct6.toml"));
  design::TransmissionProblem p({side(set, 5, 0.6, ""), side(set, 6, 0.4, "")}, design::Objective::Worst, 2);
  const std::vector<optim::Variable> vars = p.variables();
  ASSERT_EQ(vars.size(), 4u + 4u + 1u);
  EXPECT_EQ(vars.back().name, "worst_time_ms");
  const double worst_start_ms = std::max(p.side(0).start_evaluation().objective_s, p.side(1).start_evaluation().objective_s) * 1e3;
  EXPECT_DOUBLE_EQ(vars.back().start, worst_start_ms) << "t starts at the slower side's worst point";
  std::vector<double> x = p.start();
  x.back() = 250.0;
  const optim::PointValues v = p.evaluate(x);
  EXPECT_DOUBLE_EQ(v.objective, 0.250);
  const std::vector<std::string> names = p.constraint_names();
  ASSERT_EQ(names.size(), v.constraints.size());
  for (std::size_t k = 0; k < 2; ++k) {
    const design::DesignEvaluation e = p.side(k).evaluator().evaluate(p.side_design(k, x));
    const std::string gear = "gear" + std::to_string(e.design.gear.number) + ".epigraph_";
    std::size_t seen = 0;
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i].rfind(gear, 0) == 0) {
        const int point = std::stoi(names[i].substr(gear.size())) - 1;
        const design::PointResult& r = e.points.at(static_cast<std::size_t>(point));
        EXPECT_NEAR(v.constraints[i], (0.250 - r.time_s) / r.point.time_limit_s, 1e-12) << names[i];
        ++seen;
      }
    EXPECT_EQ(seen, e.points.size()) << "one epigraph condition per point of gear " << e.design.gear.number;
  }
  const long before = p.side_evaluations();
  x.back() = 200.0;
  EXPECT_DOUBLE_EQ(p.evaluate(x).objective, 0.200);
  EXPECT_EQ(p.side_evaluations(), before) << "t moved alone: every side's cached evaluation answers";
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
