// The synchroniser design problem on the default 4th gear: NLopt and Ipopt agree, the optimum
// is feasible when re-simulated and re-checked by constraints/, no feasible point of a 6x6x6x6
// grid over the same bounds beats it, and results repeat for a seed and any thread count.

#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "syncopt/design/gear_optimum.hpp"
#include "syncopt/design/synchroniser_problem.hpp"
#include "syncopt/cases/case_loader.hpp"
#include "syncopt/constraints/assessment.hpp"
#include "syncopt/optim/solve.hpp"
#include "syncopt/tests/support/run_cli.hpp"

namespace syncopt::apps {
namespace {

using design::SynchroniserProblem;

model::Case fourth_gear() { return cases::load_case_file(test::bundled_case("paper_4th_gear.toml")).gears.front(); }

optim::SolveResult solve_with(optim::Backend backend, SynchroniserProblem& p) {
  optim::SolverOptions o;
  o.backend = backend;
  return optim::solve(p, o);
}

class DefaultGear : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    problem_ = new SynchroniserProblem(fourth_gear(), 1, design::Objective::Design);
    nlopt_ = new optim::SolveResult(solve_with(optim::Backend::NLopt, *problem_));
    ipopt_ = new optim::SolveResult(solve_with(optim::Backend::Ipopt, *problem_));
  }
  static void TearDownTestSuite() {
    delete problem_;
    delete nlopt_;
    delete ipopt_;
  }
  static SynchroniserProblem* problem_;
  static optim::SolveResult* nlopt_;
  static optim::SolveResult* ipopt_;
};
SynchroniserProblem* DefaultGear::problem_ = nullptr;
optim::SolveResult* DefaultGear::nlopt_ = nullptr;
optim::SolveResult* DefaultGear::ipopt_ = nullptr;

TEST_F(DefaultGear, NloptAndIpoptAgree) {
  ASSERT_TRUE(nlopt_->feasible) << nlopt_->message;
  ASSERT_TRUE(ipopt_->feasible) << ipopt_->message;
  EXPECT_NEAR(nlopt_->values.objective, ipopt_->values.objective, 5e-3 * ipopt_->values.objective);
  EXPECT_NEAR(nlopt_->x[0], ipopt_->x[0], 0.1); // deg
  EXPECT_NEAR(nlopt_->x[1], ipopt_->x[1], 0.1); // mm
  EXPECT_NEAR(nlopt_->x[3], ipopt_->x[3], 0.1); // mm: the package's room to the input shaft
  // The chamfer angle is held by no active condition (cone lock, the cone diameter's bound and
  // the package hold the others), and the mean over the alignments hardly tells 62-67 deg apart:
  // where the two answers differ, each one's chamfer angle in the other's design costs under 0.1 %.
  std::vector<double> swapped = nlopt_->x;
  swapped[2] = ipopt_->x[2];
  EXPECT_NEAR(problem_->evaluate(swapped).objective, nlopt_->values.objective, 1e-3 * nlopt_->values.objective);
}

TEST_F(DefaultGear, OptimumBeatsTheBaselineAndRechecksFeasible) {
  const double baseline = problem_->evaluate(problem_->start()).objective;
  EXPECT_LT(nlopt_->values.objective, baseline);
  const model::Case design = problem_->design(nlopt_->x);
  const constraints::GearAssessment a = constraints::assess_gear(design);
  EXPECT_TRUE(a.feasible);
  for (const auto& r : a.constraints) EXPECT_TRUE(r.satisfied()) << r.name << " " << r.margin;
  // The cone angle sits on the friction lock (mu_C,S / sin(alpha) = 0.95 with the design margin).
  EXPECT_NEAR(std::sin(design.cone.angle_rad), 0.11 / 0.95, 1e-4);
}

TEST_F(DefaultGear, NoFeasibleGridPointIsBetter) {
  const auto vars = problem_->variables();
  double best_grid = INFINITY;
  constexpr int kN = 6;
  std::vector<double> x(4);
  for (int a = 0; a < kN; ++a)
    for (int b = 0; b < kN; ++b)
      for (int c = 0; c < kN; ++c)
        for (int d = 0; d < kN; ++d) {
          const int idx[4] = {a, b, c, d};
          for (int i = 0; i < 4; ++i) x[i] = vars[i].lower + (vars[i].upper - vars[i].lower) * idx[i] / (kN - 1);
          const optim::PointValues v = problem_->evaluate(x);
          bool feasible = v.ok;
          for (double m : v.constraints) feasible = feasible && m >= 0;
          if (feasible) best_grid = std::min(best_grid, v.objective);
        }
  ASSERT_TRUE(std::isfinite(best_grid)); // the grid has feasible points
  EXPECT_LE(nlopt_->values.objective, best_grid * 1.005);
  EXPECT_LE(ipopt_->values.objective, best_grid * 1.005);
}

// Issue 36 item 14: Ctrl-C after the solves (the re-check and the rounding's 16 grid points, each
// a whole scope: 78 s on a 2,040-point envelope) ended the job anyway; the token is looked at
// before each of those steps, and each is said as it begins.
TEST(Optimise, ACancelAfterTheSolvesStopsBeforeTheNextStep) {
  for (const std::string stop_at : {"re-checking the optimum", "rounding to the manufacturing grid, point 3 of 16"}) {
    parallel::CancelToken token;
    optim::SolverOptions o;
    o.max_evaluations = 40;
    o.cancel = &token;
    std::vector<std::string> said;
    const auto finishing = [&](const std::string& what) {
      said.push_back(what);
      if (what == stop_at) token.cancel();
    };
    EXPECT_THROW(design::optimise_gear(fourth_gear(), optim::Backend::NLopt, o, {1}, design::Objective::Design, 2, nullptr, finishing),
                 parallel::Cancelled)
        << stop_at;
    ASSERT_FALSE(said.empty());
    EXPECT_EQ(said.front(), "checking the case's design");
    EXPECT_EQ(said.back(), stop_at) << "nothing begins after the cancel";
  }
}

TEST(Optimise, SameSeedAndAnyThreadCountGiveTheSameResult) {
  const auto dir = test::scratch_dir("optimise");
  const std::string args = "optimise --case '" + test::bundled_case("dct6.toml").string() +
                           "' --gear all --solver nlopt --starts 2 --seed 7 --max-evaluations 60 --json";
  const test::CliResult one = test::run_cli(args + " --threads 1", dir);
  const test::CliResult two = test::run_cli(args + " --threads 2", dir);
  ASSERT_EQ(one.exit_code, two.exit_code) << one.err << two.err;
  auto strip = [](std::string s) { // wall times differ, nothing else may
    auto j = nlohmann::json::parse(s);
    for (auto& g : j["gears"]) g.erase("wall_s");
    j.erase("provenance"); // the command line and date
    return j;
  };
  EXPECT_EQ(strip(one.out), strip(two.out));
  const auto j = strip(one.out);
  ASSERT_EQ(j["gears"].size(), 6u);
  for (const auto& g : j["gears"])
    for (const char* key : {"gear", "solver", "status", "design", "objective_s", "baseline_objective_s", "active_constraints",
                            "margins", "evaluations"})
      EXPECT_TRUE(g.contains(key)) << key;
}

} // namespace
} // namespace syncopt::apps

namespace syncopt::apps {
namespace {

TEST(Optimise, WrittenOptimaPassCheckStrict) {
  // The optimised case file is loadable as is, and every optimum passes `syncopt check`, even
  // with the cone angle exactly on the friction-lock limit (the file keeps every bit).
  const auto dir = test::scratch_dir("optimise_out");
  const test::CliResult r = test::run_cli("optimise --solver both --out '" + (dir / "o").string() + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* solver : {"nlopt", "ipopt"}) {
    const auto file = dir / "o" / ("optimised_gear4_" + std::string(solver) + ".toml");
    ASSERT_TRUE(std::filesystem::exists(file)) << file;
    const test::CliResult check = test::run_cli("check --case '" + file.string() + "' --strict", dir);
    EXPECT_EQ(check.exit_code, 0) << solver << "\n" << check.out << check.err;
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "o" / "evaluations_gear4_nlopt.csv"));
}

} // namespace
} // namespace syncopt::apps
