// Trade-off fronts (design/pareto.hpp): a front is non-dominated and monotone, each point
// passes `check`, its ends match single-objective optimisations, and the CLI reports it.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/design/pareto.hpp"
#include "syncopt/tests/support/run_cli.hpp"

namespace syncopt::design {
namespace {

model::Case gear4() { return cases::load_case_file(test::bundled_case("dct6.toml")).gear(4); }

TEST(Pareto, ConeDiameterFrontIsMonotoneFeasibleAndEndsAtTheOptima) {
  const model::Case c = gear4();
  SynchroniserProblem problem(c, c.cone.count, Objective::Design);
  optim::SolverOptions options;
  const Front front = pareto_front(problem, Measure::ConeDiameter, 5, {optim::Backend::NLopt}, options);
  ASSERT_EQ(front.points.size(), 5u) << "every level of the cone diameter is a distinct trade-off";
  for (std::size_t i = 1; i < front.points.size(); ++i) {
    EXPECT_GT(front.points[i].objective_s, front.points[i - 1].objective_s) << i; // slower ...
    EXPECT_LT(front.points[i].measure, front.points[i - 1].measure) << i;         // ... for a smaller cone
  }
  for (const FrontPoint& p : front.points) {
    EXPECT_TRUE(p.feasible);
    EXPECT_TRUE(constraints::assess_gear(p.design).feasible) << p.measure; // what `check` says
    if (std::isfinite(p.epsilon)) {
      EXPECT_LE(p.measure, p.epsilon * (1 + 1e-9));
    }
  }
  // The fastest end is the single-objective optimum, here found independently by Ipopt.
  SynchroniserProblem independent(c, c.cone.count, Objective::Design);
  options.backend = optim::Backend::Ipopt;
  const optim::SolveResult fastest = optim::solve(independent, options);
  ASSERT_TRUE(fastest.feasible);
  EXPECT_NEAR(front.points.front().objective_s, fastest.values.objective, 5e-3 * fastest.values.objective);
  // The other end is the smallest diameter the constraints allow: its lower bound here.
  EXPECT_NEAR(front.points.back().measure, 2e3 * c.bounds.min(model::DesignVariable::ConeRadius), 1e-6);
  EXPECT_GT(front.knee, 0);
  EXPECT_LT(front.knee, 4);
}

TEST(ParetoCli, JsonFrontAndLoadableCases) {
  const auto dir = test::scratch_dir("pareto");
  const std::string out = (dir / "front").string();
  const test::CliResult r = test::run_cli("pareto --case '" + test::bundled_case("dct6.toml").string() +
                                              "' --gear 4 --versus cone_diameter --points 3 --json --out '" + out + "'",
                                          dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["gear"], 4);
  EXPECT_EQ(j["versus"], "cone_diameter");
  ASSERT_EQ(j["front"].size(), 3u);
  for (const auto& p : j["front"]) {
    for (const char* key : {"design", "objective_s", "mean_cone_diameter_mm", "feasible"}) EXPECT_TRUE(p.contains(key)) << key;
    EXPECT_TRUE(p["feasible"].get<bool>());
  }
  EXPECT_EQ(j["knee"], 1);
  for (const char* f : {"pareto.csv", "pareto.svg", "front_0.toml", "front_2.toml"})
    EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(out) / f)) << f;
  const test::CliResult check = test::run_cli("check --strict --case '" + out + "/front_2.toml'", dir);
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
  const test::CliResult bad = test::run_cli("pareto --versus mass", dir);
  EXPECT_EQ(bad.exit_code, 2);
}

TEST(ParetoCli, AnyThreadCountGivesTheSameFrontAndSensitivities) {
  const auto dir = test::scratch_dir("pareto_threads");
  const std::string dct6 = "--case '" + test::bundled_case("dct6.toml").string() + "' ";
  for (const std::string args : {"pareto --gear 4 --versus cone_diameter --points 3 --json", "sensitivity --json"}) {
    const test::CliResult one = test::run_cli(dct6 + args + " --threads 1", dir);
    const test::CliResult two = test::run_cli(dct6 + args + " --threads 2", dir);
    ASSERT_EQ(one.exit_code, 0) << one.err;
    EXPECT_EQ(one.exit_code, two.exit_code);
    EXPECT_EQ(test::without_provenance(one.out), test::without_provenance(two.out)) << args;
  }
}

} // namespace
} // namespace syncopt::design
