// The optimisation layer on analytic problems with known optima, run through every back end
// (as a solver library tests its own): an active constraint, an infeasible start, a region that cannot be
// evaluated, seeds that reproduce.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>

#include "syncopt/common/input_error.hpp"
#include "syncopt/optim/evaluation_log.hpp"
#include "syncopt/optim/backend.hpp"
#include "syncopt/optim/recorder.hpp"
#include "syncopt/optim/solve.hpp"

namespace syncopt::optim {
namespace {

// min (x0 - 1)^2 + (x1 - 2)^2  s.t.  x0 + x1 <= 2, box [-5, 5]^2: optimum (0.5, 1.5), f = 0.5,
// the constraint active: the smallest problem on which a back end can mistake its stopping
// tolerance for feasibility.
class Quadratic : public Problem {
 public:
  Quadratic(double x0 = 0, double x1 = 0, bool analytic = true) : start_{x0, x1}, analytic_(analytic) {}
  std::vector<Variable> variables() const override {
    return {{"x0", "", -5, 5, start_[0]}, {"x1", "", -5, 5, start_[1]}};
  }
  std::vector<std::string> constraint_names() const override { return {"sum"}; }
  PointValues evaluate(const std::vector<double>& x) override {
    PointValues v;
    if (x[0] > unevaluable_above_) {
      v.ok = false;
      v.error = "outside the model";
      return v;
    }
    v.objective = (x[0] - 1) * (x[0] - 1) + (x[1] - 2) * (x[1] - 2);
    v.constraints = {2 - x[0] - x[1]};
    return v;
  }
  bool constraint_gradient(int, const std::vector<double>&, std::vector<double>& g) override {
    if (!analytic_) return false;
    g = {-1, -1};
    return true;
  }
  double unevaluable_above_ = 1e300;

 private:
  double start_[2];
  bool analytic_;
};

struct Method {
  std::string backend, algorithm;
  double tolerance; // on x: the methods' own accuracy at these settings
};

class AnalyticProblems : public ::testing::TestWithParam<Method> {};

SolverOptions options_for(const Method& b) {
  SolverOptions o;
  o.backend = parse_backend(b.backend).value();
  o.algorithm = b.algorithm;
  o.max_evaluations = 2000;
  o.relative_tolerance = 1e-8;
  o.finite_difference_step = 1e-7;
  return o;
}

TEST_P(AnalyticProblems, ConvergesToTheActiveConstraintOptimum) {
  Quadratic p;
  const SolveResult r = solve(p, options_for(GetParam()));
  EXPECT_TRUE(r.feasible) << r.message;
  EXPECT_NEAR(r.x[0], 0.5, GetParam().tolerance) << r.message;
  EXPECT_NEAR(r.x[1], 1.5, GetParam().tolerance);
  EXPECT_NEAR(r.values.objective, 0.5, 4 * GetParam().tolerance);
  EXPECT_NEAR(r.values.constraints[0], 0.0, 1e-5); // active
  EXPECT_EQ(r.evaluations, static_cast<int>(r.record.size()));
}

TEST_P(AnalyticProblems, ReachesItFromAnInfeasibleStartWithNumericalGradients) {
  Quadratic p(4.5, 4.5, false); // x0 + x1 = 9 > 2
  const SolveResult r = solve(p, options_for(GetParam()));
  EXPECT_TRUE(r.feasible) << r.message;
  EXPECT_NEAR(r.x[0], 0.5, 10 * GetParam().tolerance) << r.message;
  EXPECT_NEAR(r.x[1], 1.5, 10 * GetParam().tolerance);
}

TEST_P(AnalyticProblems, AnUnevaluableRegionIsAReportedOutcome) {
  Quadratic p(-4, 0);
  p.unevaluable_above_ = 0.3; // the optimum (0.5, 1.5) cannot be evaluated
  const SolveResult r = solve(p, options_for(GetParam()));
  // No crash: the failed points are in the record, and the answer is an evaluable feasible point
  // left of x0 = 0.3, far better than the start (f = 29; the best there is f = 0.58 at (0.3, 1.7)).
  EXPECT_LE(r.x[0], 0.3);
  EXPECT_TRUE(r.values.ok);
  EXPECT_TRUE(r.feasible);
  bool saw_failure = false;
  for (const Evaluation& e : r.record) saw_failure = saw_failure || !e.values.ok;
  EXPECT_TRUE(saw_failure) << "the solver never stepped into the region: the test proves nothing";
  EXPECT_LT(r.values.objective, 1.0);
  EXPECT_GE(r.values.objective, 0.58 - 1e-9);
}

// --max-evaluations bounds each start (issue 36 item 15: Ipopt's 10 ran 56, its max_iter a fifth
// of the budget with an iteration costing a point and its differences; ISRES ran five times it).
TEST_P(AnalyticProblems, KeepsTheEvaluationBudget) {
  for (int budget : {7, 12, 40}) {
    Quadratic p(4.5, 4.5, false);
    SolverOptions o = options_for(GetParam());
    o.max_evaluations = budget;
    const SolveResult r = solve(p, o);
    EXPECT_LE(r.evaluations, budget) << r.message;
    EXPECT_GE(r.evaluations, std::min(budget, 4)) << r.message; // it did search
    EXPECT_EQ(r.evaluations, static_cast<int>(r.record.size()));
  }
}

INSTANTIATE_TEST_SUITE_P(Optim, AnalyticProblems,
                         ::testing::Values(Method{"nlopt", "cobyla", 1e-4}, Method{"nlopt", "slsqp", 1e-4},
                                           Method{"nlopt", "isres", 1e-3},
                                           Method{"ipopt", "", 1e-4}),
                         [](const auto& info) { return info.param.backend + "_" + (info.param.algorithm.empty() ? "default" : info.param.algorithm); });

TEST(Optim, SameSeedSameRecord) {
  SolverOptions o;
  o.algorithm = "isres";
  o.starts = 3;
  o.seed = 42;
  o.max_evaluations = 300;
  Quadratic a, b;
  const SolveResult ra = solve(a, o), rb = solve(b, o);
  ASSERT_EQ(ra.record.size(), rb.record.size());
  for (size_t i = 0; i < ra.record.size(); ++i) EXPECT_EQ(ra.record[i].x, rb.record[i].x) << i;
  EXPECT_EQ(ra.x, rb.x);
}

// The quadratic with its constraint differentiated numerically, declared safe to evaluate on
// several threads; it counts its evaluations so the test can see they overlapped in number.
class ConcurrentQuadratic : public Quadratic {
 public:
  ConcurrentQuadratic() : Quadratic(0, 0, false) {}
  bool concurrent_evaluation() const override { return true; }
  PointValues evaluate(const std::vector<double>& x) override {
    ++calls;
    return Quadratic::evaluate(x);
  }
  std::atomic<int> calls{0};
};

// Finite differences evaluated together give the same record, point for point and in the same
// order, as one after another: a result never depends on the thread count.
TEST(Optim, ConcurrentFiniteDifferencesGiveTheSameRecord) {
  for (const Backend backend : {Backend::Ipopt, Backend::NLopt}) {
    SolverOptions o;
    o.backend = backend;
    o.algorithm = backend == Backend::NLopt ? "slsqp" : "";
    o.max_evaluations = 300;
    ConcurrentQuadratic serial, parallel;
    o.threads = 1;
    const SolveResult a = solve(serial, o);
    o.threads = 4;
    const SolveResult b = solve(parallel, o);
    ASSERT_EQ(a.record.size(), b.record.size()) << name_of(backend);
    for (size_t i = 0; i < a.record.size(); ++i) {
      EXPECT_EQ(a.record[i].x, b.record[i].x) << name_of(backend) << " " << i;
      EXPECT_EQ(a.record[i].values.objective, b.record[i].values.objective) << name_of(backend) << " " << i;
    }
    EXPECT_EQ(a.x, b.x) << name_of(backend);
    EXPECT_EQ(serial.calls.load(), parallel.calls.load()) << name_of(backend);
    EXPECT_NEAR(b.x[0], 0.5, 1e-3) << name_of(backend);
  }
}

// The names options and outputs use read back as the same choice; anything else is no choice.
TEST(Optim, ChoiceNamesRoundTrip) {
  for (const Backend b : {Backend::NLopt, Backend::Ipopt}) EXPECT_EQ(parse_backend(name_of(b)), b);
  EXPECT_EQ(resolved_algorithm(info_of(Backend::NLopt), ""), "cobyla");
  EXPECT_EQ(resolved_algorithm(info_of(Backend::NLopt), "isres"), "isres");
  EXPECT_EQ(resolved_algorithm(info_of(Backend::Ipopt), ""), "");
  EXPECT_TRUE(offers_algorithm(info_of(Backend::NLopt), "slsqp"));
  EXPECT_FALSE(offers_algorithm(info_of(Backend::NLopt), "mma"));
  EXPECT_FALSE(offers_algorithm(info_of(Backend::Ipopt), "slsqp"));
  EXPECT_EQ(backend_with(&BackendCapabilities::multipliers), &info_of(Backend::Ipopt));
  // solve() refuses an algorithm its back end does not offer, in the option's words.
  for (const auto& [backend, name] : {std::pair{Backend::NLopt, "mma"}, std::pair{Backend::Ipopt, "slsqp"}}) {
    SolverOptions o;
    o.backend = backend;
    o.algorithm = name;
    Quadratic q;
    try {
      (void)solve(q, o);
      ADD_FAILURE() << name;
    } catch (const common::InputError& e) {
      EXPECT_EQ(e.field(), "algorithm") << e.what();
    }
  }
  EXPECT_FALSE(parse_backend("NLopt").has_value());
  EXPECT_EQ(name_of(SolveStatus::IterationLimit), "iteration_limit");
}

// Linear constraints c_k = x_k without closed-form gradients, over many variables: the joint
// transmission problem's shape (22 variables). Counts what it is asked to evaluate.
class ManyVariables : public Problem {
 public:
  static constexpr int kVariables = 22, kConstraints = 40;
  std::vector<Variable> variables() const override { return std::vector<Variable>(kVariables, Variable{"x", "", 0.0, 1.0, 0.5}); }
  std::vector<std::string> constraint_names() const override { return std::vector<std::string>(kConstraints, "c"); }
  PointValues evaluate(const std::vector<double>& x) override {
    ++evaluations;
    PointValues v;
    for (int k = 0; k < kConstraints; ++k) v.constraints.push_back((k + 1) * x[static_cast<std::size_t>(k % kVariables)]);
    return v;
  }
  int evaluations = 0;
};

// Every constraint without a gradient is differenced over the same n + 1 points: the point cache
// holds them all, so a Jacobian costs n + 1 evaluations, not one stencil per constraint (with a
// cache of 16, Ipopt's first Jacobian of 22 variables used up a transmission's budget).
TEST(Optim, AJacobianOfManyVariablesEvaluatesEachPointOnce) {
  ManyVariables p;
  SolverOptions o;
  Recorder r(p, o);
  std::vector<double> u(ManyVariables::kVariables, 0.5), grad(ManyVariables::kVariables);
  for (int k = 0; k < ManyVariables::kConstraints; ++k) {
    r.constraint_gradient(k, u.data(), grad.data());
    for (int i = 0; i < ManyVariables::kVariables; ++i)
      EXPECT_NEAR(grad[static_cast<std::size_t>(i)], i == k % ManyVariables::kVariables ? k + 1.0 : 0.0, 1e-6) << k << " " << i;
  }
  EXPECT_EQ(p.evaluations, ManyVariables::kVariables + 1);
}

// A chained Rosenbrock function whose every evaluation burns about a millisecond of CPU: many
// iterations from the middle of the box, each costing a stencil.
class SlowRosenbrock : public Problem {
 public:
  std::vector<Variable> variables() const override { return std::vector<Variable>(8, Variable{"x", "", -2.0, 2.0, 0.5}); }
  std::vector<std::string> constraint_names() const override { return {}; }
  PointValues evaluate(const std::vector<double>& x) override {
    volatile double burn = 0;
    for (int i = 0; i < 1000000; ++i) burn = burn + 1e-9 * i;
    PointValues v;
    for (std::size_t i = 0; i + 1 < x.size(); ++i) v.objective += 100 * std::pow(x[i + 1] - x[i] * x[i], 2) + std::pow(1 - x[i], 2);
    return v;
  }
};

// Ipopt's CPU-time guard is the option's (the transmission's joint solve scales it): a limit far
// below one iteration's cost ends the solve on it, said in the message as its own cause, and a
// limit that is not a positive finite number is refused before any evaluation.
TEST(Optim, IpoptsCpuTimeLimitIsTheOptionsAndNamedWhenItEnds) {
  SlowRosenbrock p;
  SolverOptions o;
  o.backend = Backend::Ipopt;
  o.max_evaluations = 1000;
  o.max_cpu_s = 1e-4;
  const SolveResult r = solve(p, o);
  EXPECT_EQ(r.status, SolveStatus::IterationLimit) << r.message;
  EXPECT_NE(r.message.find("its CPU-time limit of 0.0001 s ended it"), std::string::npos) << r.message;
  EXPECT_LT(r.evaluations, 1000);
  for (double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    o.max_cpu_s = bad;
    EXPECT_THROW(solve(p, o), std::invalid_argument) << bad;
  }
}

} // namespace
} // namespace syncopt::optim

// optimise --resume's record: every bit of every value back, a line cut short by a kill left
// out, anything else refused with its line.
TEST(EvaluationLog, TextRestoresEveryBitAndRefusesWhatSyncoptDidNotWrite) {
  std::vector<syncopt::optim::Evaluation> record(3);
  record[0] = {0, {0.1, 1.0 / 3.0, 7e-300}, {0.118849, {0.25, -1e-17, 5.0}, true, ""}, true};
  record[1] = {1, {-2.5, std::nextafter(1.0, 2.0), 4.94e-324}, {-0.0, {}, false, "solver failed:\nline two"}, false};
  record[2] = {2, {1e300, -1e-300, 0.0}, {1.0 / 7.0, {1.0 / 9.0}, true, ""}, true};
  const std::string text = syncopt::optim::evaluations_text(record);
  const auto back = syncopt::optim::evaluations_from_text(text, "log");
  ASSERT_EQ(back.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(back[i].start, record[i].start);
    EXPECT_EQ(back[i].x, record[i].x); // exact equality: the replay finds points by their bits
    EXPECT_EQ(back[i].values.objective, record[i].values.objective);
    EXPECT_EQ(back[i].values.constraints, record[i].values.constraints);
    EXPECT_EQ(back[i].values.ok, record[i].values.ok);
  }
  EXPECT_TRUE(std::signbit(back[1].values.objective));
  EXPECT_EQ(back[1].values.error, "solver failed: line two");
  const syncopt::optim::EvaluationReplay replay(back);
  ASSERT_NE(replay.find(record[2].x), nullptr);
  EXPECT_EQ(replay.find(record[2].x)->objective, 1.0 / 7.0);
  EXPECT_EQ(replay.find({1e300, -1e-300, 1e-320}), nullptr);
  // A last line cut short (the run killed while writing) is left out; the rest is kept.
  EXPECT_EQ(syncopt::optim::evaluations_from_text(text.substr(0, text.size() - 5), "log").size(), 2u);
  auto refused = [](const std::string& bad) {
    try {
      (void)syncopt::optim::evaluations_from_text(bad, "log");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(refused("0 1 0x1p+0 0x1p+0 0 1\n").find("log:1: the first line is not"), std::string::npos);
  const std::string header = text.substr(0, text.find('\n') + 1);
  EXPECT_NE(refused(header + "0 1 0x1p+0 0x1p+0 0 7\n").find("log:2: no ok flag in [0, 1]"), std::string::npos);
  EXPECT_NE(refused(header + "0 2 0x1p+0 abc 0x1p+0 0 1\n").find("log:2: 'abc' is not a number"), std::string::npos);
  EXPECT_NE(refused(header + "0 1 nan 0x1p+0 0 1\n").find("log:2: a variable is not finite"), std::string::npos);
}
