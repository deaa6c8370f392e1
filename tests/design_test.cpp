// The design/ module: the operating envelope (points, weights, cold acceptance), the robust
// objectives against independent evaluations (the mean as a hand-weighted sum, the worst case
// as the largest point of a brute-force run), NLopt and Ipopt agreeing on both, and the
// constraint registry as the one list of names.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include <nlohmann/json.hpp>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/constraints/registry.hpp"
#include "syncopt/design/synchroniser_problem.hpp"
#include "syncopt/optim/solve.hpp"
#include "syncopt/tests/support/run_cli.hpp"

namespace syncopt::design {
namespace {

constexpr double kRpm = model::kRadSPerRpm;

model::Case dct6_gear(int gear, const std::vector<std::string>& overrides = {}) {
  return cases::load_case_file(test::bundled_case("dct6.toml"), overrides).gear(gear);
}

// A small envelope (8 points, 2 alignments each) that the tests can afford to optimise over.
const std::vector<std::string> kSmallEnvelope = {
    "envelope.engine_speeds_rpm=[1500.0, 4000.0]", "envelope.speed_weights=[0.7, 0.3]",
    "envelope.oil_temps_c=[80.0, 40.0]",          "envelope.temp_weights=[0.25, 0.75]",
    "envelope.friction=\"nominal\""};

TEST(Envelope, PointsAndWeightsOfTheBundledCase) {
  const model::Case c = dct6_gear(4);
  const std::vector<EnvelopePoint> points = envelope_points(c);
  // 3-4 up and 5-4 down, 3 speeds, 3 temperatures, 2 friction ends.
  ASSERT_EQ(points.size(), 36u);
  const double total = std::accumulate(points.begin(), points.end(), 0.0, [](double a, const EnvelopePoint& p) { return a + p.weight; });
  EXPECT_NEAR(total, 1.0, 1e-12);
  // The 5-4 downshift at 3000 rpm and 40 degC, low friction: 0.5 (down) x 0.35 x 0.3 over the
  // unnormalised total 2 (two friction corners of weight 1 each).
  const auto it = std::find_if(points.begin(), points.end(), [](const EnvelopePoint& p) {
    return !p.upshift && std::abs(p.engine_speed_rad_s - 3000 * kRpm) < 1e-9 && std::abs(p.oil_temperature_k - 313.15) < 1e-9 &&
           p.friction == FrictionCorner::Low;
  });
  ASSERT_NE(it, points.end());
  EXPECT_NEAR(it->weight, 0.5 * 0.35 * 0.3 / 2.0, 1e-15);
  EXPECT_EQ(it->previous_gear, 5);
  EXPECT_DOUBLE_EQ(it->time_limit_s, 0.4);
  // 20 degC is below cold_below_c = 30: the cold limit, and no drag-map margins.
  for (const EnvelopePoint& p : points) {
    EXPECT_EQ(p.cold, p.oil_temperature_k < 303.15) << p.label();
    EXPECT_DOUBLE_EQ(p.time_limit_s, p.cold ? 0.8 : 0.4) << p.label();
  }
  // The top gear has no gear above it: the 5-6 upshift alone, with all the weight.
  const std::vector<EnvelopePoint> sixth = envelope_points(dct6_gear(6));
  ASSERT_EQ(sixth.size(), 18u);
  for (const EnvelopePoint& p : sixth) EXPECT_TRUE(p.upshift);
}

TEST(Envelope, FrictionCornersScaleBothFrictions) {
  const model::Case c = dct6_gear(4);
  EnvelopePoint p = envelope_points(c).front();
  p.friction = FrictionCorner::Low;
  const model::Case low = case_at(c, p);
  EXPECT_DOUBLE_EQ(low.cone.friction_dynamic, c.cone.friction_dynamic * 0.9);
  EXPECT_DOUBLE_EQ(low.cone.friction_static, c.cone.friction_static * 0.9);
  EXPECT_DOUBLE_EQ(low.chamfer.friction, c.chamfer.friction * 0.9);
  EXPECT_EQ(low.operating.previous_gear, p.previous_gear);
  EXPECT_FALSE(low.operating.initial_slip_rad_s.has_value() && p.previous_gear != c.operating.previous_gear);
}

// Each point simulated from scratch, without the evaluator's prefix reuse or aggregation.
std::vector<double> brute_force_point_times(const model::Case& design, const std::vector<EnvelopePoint>& points, int alignments) {
  std::vector<double> times;
  for (const EnvelopePoint& p : points) {
    const model::Case c = case_at(design, p);
    const auto drag = model::make_shift_drag(c);
    double sum = 0;
    int engaged = 0;
    for (int k = 0; k < alignments; ++k) {
      const double alignment = (k + 0.5) * 2.0 * model::kPi / c.chamfer.teeth / alignments;
      const model::EngagementResult r = model::EngagementSimulator(c, *drag).simulate(alignment);
      if (r.outcome == model::Outcome::Engaged) sum += r.total_time_s.value(), ++engaged;
    }
    EXPECT_EQ(engaged, alignments) << p.label();
    times.push_back(sum / engaged);
  }
  return times;
}

TEST(DesignEvaluator, MeanIsTheHandWeightedSum) {
  const model::Case c = dct6_gear(4, kSmallEnvelope);
  const DesignEvaluator mean(c, Objective::Mean);
  const DesignEvaluation e = mean.evaluate(c);
  ASSERT_EQ(e.points.size(), 8u);
  const std::vector<double> times = brute_force_point_times(c, mean.points(), c.envelope.alignments);
  // Weights by hand: shift 0.5 each, speeds 0.7 / 0.3, temperatures 0.25 / 0.75 (sum 1).
  double expected = 0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const EnvelopePoint& p = mean.points()[i];
    const double w = 0.5 * (p.engine_speed_rad_s < 2000 * kRpm ? 0.7 : 0.3) * (p.oil_temperature_k > 330 ? 0.25 : 0.75);
    EXPECT_NEAR(p.weight, w, 1e-15);
    expected += w * times[i];
  }
  EXPECT_NEAR(e.objective_s, expected, 1e-12 * expected);
  // The worst objective of the same design is the largest of the same times.
  const DesignEvaluation w = DesignEvaluator(c, Objective::Worst).evaluate(c);
  EXPECT_NEAR(w.objective_s, *std::max_element(times.begin(), times.end()), 1e-12);
}

TEST(DesignEvaluator, AnObjectiveOverTheEnvelopeNeedsOne) {
  model::Case c = dct6_gear(4);
  c.envelope = model::OperatingEnvelope{};
  EXPECT_THROW(DesignEvaluator(c, Objective::Mean), std::invalid_argument);
  EXPECT_THROW(choice_from<Objective>("objective", "median"), std::invalid_argument);
}

TEST(DesignEvaluator, OptimiserAndRecheckSeeTheSameEngagements) {
  const model::Case c = dct6_gear(4);
  const DesignEvaluator evaluator(c, Objective::Design);
  const DesignEvaluation e = evaluator.evaluate(c);
  // The thermal evidence is the design shift at the case's own alignment, as `check` simulates it.
  const constraints::GearAssessment checked = constraints::assess_gear(c);
  ASSERT_FALSE(e.shifts.empty());
  EXPECT_EQ(e.shifts.front().result.total_time_s, checked.shifts.front().result.total_time_s);
  EXPECT_EQ(e.shifts.front().result.friction_work_j, checked.shifts.front().result.friction_work_j);
  const constraints::GearAssessment re = evaluator.recheck(e);
  ASSERT_EQ(re.constraints.size(), checked.constraints.size());
  for (std::size_t i = 0; i < re.constraints.size(); ++i) {
    EXPECT_EQ(re.constraints[i].name, checked.constraints[i].name);
    EXPECT_EQ(re.constraints[i].margin, checked.constraints[i].margin) << re.constraints[i].name;
  }
}

optim::SolveResult solve(SynchroniserProblem& p, optim::Backend backend) {
  optim::SolverOptions o;
  o.backend = backend;
  return optim::solve(p, o);
}

class RobustGear4 : public ::testing::TestWithParam<Objective> {};

TEST_P(RobustGear4, SolversAgreeAndTheOptimumIsTheBruteForceValue) {
  const model::Case c = dct6_gear(4, kSmallEnvelope);
  SynchroniserProblem problem(c, c.cone.count, GetParam());
  const optim::SolveResult nlopt = solve(problem, optim::Backend::NLopt);
  const optim::SolveResult ipopt = solve(problem, optim::Backend::Ipopt);
  ASSERT_TRUE(nlopt.feasible) << nlopt.message;
  ASSERT_TRUE(ipopt.feasible) << ipopt.message;
  const DesignEvaluation at_nlopt = problem.evaluator().evaluate(problem.design(nlopt.x));
  const DesignEvaluation at_ipopt = problem.evaluator().evaluate(problem.design(ipopt.x));
  EXPECT_NEAR(at_nlopt.objective_s, at_ipopt.objective_s, 5e-3 * at_ipopt.objective_s);
  EXPECT_LT(at_nlopt.objective_s, problem.start_evaluation().objective_s);
  const std::vector<double> times = brute_force_point_times(problem.design(nlopt.x), problem.evaluator().points(), 2);
  if (GetParam() == Objective::Worst) {
    const double worst = *std::max_element(times.begin(), times.end());
    EXPECT_NEAR(at_nlopt.objective_s, worst, 1e-12);
    // The epigraph variable sits on the worst point (within the solvers' tolerance on t).
    EXPECT_NEAR(nlopt.x[4] * 1e-3, worst, 5e-3 * worst);
    EXPECT_GE(nlopt.x[4] * 1e-3, worst * (1 - 1e-9));
  } else {
    double expected = 0;
    for (std::size_t i = 0; i < times.size(); ++i) expected += problem.evaluator().points()[i].weight * times[i];
    EXPECT_NEAR(at_nlopt.objective_s, expected, 1e-12);
  }
  EXPECT_TRUE(problem.evaluator().recheck(at_nlopt).feasible);
}

INSTANTIATE_TEST_SUITE_P(Objectives, RobustGear4, ::testing::Values(Objective::Mean, Objective::Worst),
                         [](const auto& info) { return name_of(info.param); });

TEST(Registry, OneListOfNamesForCheckOptimiseAndTheTests) {
  for (const constraints::ConstraintSpec& s : constraints::registry()) EXPECT_FALSE(s.description.empty()) << s.name;
  const model::Case c = dct6_gear(4);
  std::vector<std::string> names;
  for (const constraints::ConstraintSpec* s : constraints::constraints_for(c)) names.emplace_back(s->name);
  // check's JSON lists the registry's constraints, in its order.
  const auto dir = test::scratch_dir("registry");
  const test::CliResult check = test::run_cli("check --case '" + test::bundled_case("dct6.toml").string() + "' --gear 4 --json", dir);
  ASSERT_LE(check.exit_code, 1) << check.err;
  std::vector<std::string> from_check;
  const nlohmann::json report = nlohmann::json::parse(check.out);
  for (const auto& r : report["gears"][0]["constraints"]) from_check.push_back(r["name"]);
  EXPECT_EQ(from_check, names);
  // The report's summary table has one column per registry constraint, in the same order.
  const test::CliResult with_report =
      test::run_cli("check --case '" + test::bundled_case("dct6.toml").string() + "' --gear 4 --out '" + (dir / "r").string() + "'", dir);
  ASSERT_EQ(with_report.exit_code, 0) << with_report.err;
  const std::string md = test::read_text(dir / "r" / "report.md");
  std::string header = md.substr(md.find("| gear | verdict | engagement [ms] |"));
  header = header.substr(0, header.find('\n'));
  std::vector<std::string> from_report;
  for (std::size_t at = 0; (at = header.find("| ", at)) != std::string::npos; at += 2) {
    const std::size_t end = header.find(" |", at + 2);
    if (end == std::string::npos) break;
    from_report.push_back(header.substr(at + 2, end - at - 2));
  }
  ASSERT_GE(from_report.size(), 3u) << header;
  from_report.erase(from_report.begin(), from_report.begin() + 3); // gear, verdict, engagement
  EXPECT_EQ(from_report, names) << header;
  // A study's margin columns are the registry's design-only constraints, by their names.
  std::vector<std::string> design_only;
  for (const constraints::ConstraintSpec* s : constraints::design_only_constraints(c)) design_only.emplace_back(s->name);
  EXPECT_EQ(design_only, (std::vector<std::string>{"cone_lock", "blocking", "geometry", "package", "cone_pressure"})); // closed form: no map, no shifts
  const test::CliResult study = test::run_cli("study --vary cone.angle_deg=normal:0.1 --samples 2 --margins --out '" +
                                                  (dir / "s").string() + "'", dir);
  ASSERT_EQ(study.exit_code, 0) << study.err;
  const std::string columns = test::read_text(dir / "s" / "study.csv").substr(0, test::read_text(dir / "s" / "study.csv").find('\n'));
  std::string margin_columns;
  for (const std::string& n : design_only) margin_columns += "," + n + "_margin";
  EXPECT_NE(columns.find(margin_columns + ",feasible,cause"), std::string::npos) << columns;
  // The design problem's conditions are the registry's optimiser conditions, then one
  // engagement condition per point.
  const SynchroniserProblem problem(c, 1, Objective::Design);
  std::vector<std::string> expected = constraints::optimiser_condition_names(c);
  expected.push_back("engages_1");
  EXPECT_EQ(problem.constraint_names(), expected);
  const std::vector<constraints::ShiftEvidence> none;
  EXPECT_EQ(constraints::optimiser_conditions({c, problem.evaluator().drag_map(), none}).size(),
            constraints::optimiser_condition_names(c).size());
}

TEST(OptimiseCli, RobustObjectiveReportsItsEnvelope) {
  const auto dir = test::scratch_dir("optimise_mean");
  std::string sets;
  for (const std::string& s : kSmallEnvelope) sets += " --set '" + s + "'";
  const test::CliResult r = test::run_cli("optimise --case '" + test::bundled_case("dct6.toml").string() +
                                              "' --gear 4 --solver nlopt --objective worst --max-evaluations 60 --json" + sets, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["objective"], "worst");
  const auto& g = j["gears"][0];
  EXPECT_EQ(g["objective"], "worst");
  ASSERT_EQ(g["envelope"].size(), 8u);
  double worst = 0;
  for (const auto& p : g["envelope"]) {
    for (const char* key : {"shift", "engine_speed_rpm", "oil_temp_c", "friction", "weight", "total_time_s", "outcome"})
      EXPECT_TRUE(p.contains(key)) << key;
    worst = std::max(worst, p["total_time_s"].get<double>());
  }
  EXPECT_EQ(g["objective_s"].get<double>(), worst);
  // Without an envelope the robust objectives are refused as bad input.
  std::string text = test::single_gear_case_text();
  text.erase(text.find("[envelope]"), text.find("[bounds]") - text.find("[envelope]"));
  test::write_text(dir / "no_envelope.toml", text);
  const test::CliResult none = test::run_cli("optimise --case '" + (dir / "no_envelope.toml").string() + "' --objective mean", dir);
  EXPECT_EQ(none.exit_code, 2) << none.err;
  EXPECT_NE(none.err.find("envelope"), std::string::npos) << none.err;
}

// Issue 36 item 2: optimise printed "baseline 114.41 ms" and "feasible" for the optimum, but
// nowhere that the baseline itself fails over the envelope (thermal -38.9 %), while check calls
// the same design feasible: two scopes, now each verdict printed with its scope and the
// condition that makes the difference.
TEST(OptimiseCli, TheBaselinesVerdictOverTheEnvelopeIsSaidWithItsFailingCondition) {
  const auto dir = test::scratch_dir("optimise_baseline");
  const std::string dct6 = "--case '" + test::bundled_case("dct6.toml").string() + "' ";
  const test::CliResult r = test::run_cli(dct6 + "optimise --gear 4 --solver nlopt --objective mean --max-evaluations 10 --json", dir);
  ASSERT_LE(r.exit_code, 1) << r.err;
  const auto g = nlohmann::json::parse(r.out)["gears"][0];
  EXPECT_FALSE(g["baseline_feasible"].get<bool>());
  ASSERT_FALSE(g["baseline_failing"].empty());
  const std::string failing = g["baseline_failing"][0].get<std::string>();
  EXPECT_EQ(failing.rfind("thermal -", 0), 0u) << failing;
  EXPECT_NE(failing.find("at envelope"), std::string::npos) << failing;
  const test::CliResult check = test::run_cli(dct6 + "check --gear 4 --json", dir);
  const auto c = nlohmann::json::parse(check.out)["gears"][0];
  EXPECT_TRUE(c["feasible"].get<bool>()) << "check's narrower scope passes the same design";
  EXPECT_NE(c["scope"].get<std::string>().find("severe shift 5-4 (4000 rpm"), std::string::npos) << c["scope"];
  const test::CliResult text = test::run_cli(dct6 + "optimise --gear 4 --solver nlopt --objective mean --max-evaluations 10", dir);
  EXPECT_NE(text.out.find("baseline (the case's design) over the same scope (the case's envelope, 36 points"), std::string::npos) << text.out;
}

// Issue 36 item 4: one design, one mean time: check's mean over the pitch sample is the number
// sensitivity (and prices) give as the design objective.
TEST(OptimiseCli, CheckAndSensitivityGiveOneMeanTimeForOneDesign) {
  const auto dir = test::scratch_dir("one_headline_time");
  const std::string args = "--case '" + test::bundled_case("dct6.toml").string() + "' --set gears.4.chamfer.angle_deg=55 ";
  const auto check = nlohmann::json::parse(test::run_cli(args + "check --gear 4 --json", dir).out)["gears"][0];
  const auto sens = nlohmann::json::parse(test::run_cli(args + "sensitivity --gear 4 --json", dir).out);
  ASSERT_FALSE(check["mean_engagement_time_s"].is_null());
  EXPECT_EQ(check["mean_over_alignments"].get<int>(), 8);
  const double from_sensitivity = sens.contains("gears") ? sens["gears"][0]["objective_s"].get<double>() : sens["objective_s"].get<double>();
  EXPECT_DOUBLE_EQ(check["mean_engagement_time_s"].get<double>(), from_sensitivity);
  EXPECT_NE(check["engagement_time_s"].get<double>(), from_sensitivity) << "the case's own alignment is another number, named apart";
}

TEST(EnvelopeInput, BadEnvelopesAreRefusedWithTheKey) {
  const auto dir = test::scratch_dir("envelope_input");
  const std::string dct6 = "--case '" + test::bundled_case("dct6.toml").string() + "'";
  for (const char* set : {"envelope.speed_weights=[1.0]", "envelope.temp_weights=[0.0, 0.0, 0.0]", "envelope.alignments=0",
                          "envelope.friction=\"worst\"", "envelope.engine_speeds_rpm=[-5.0]"}) {
    const test::CliResult r = test::run_cli("case check " + dct6 + " --set '" + std::string(set) + "'", dir);
    EXPECT_EQ(r.exit_code, 2) << set << "\n" << r.out << r.err;
    const std::string key(set, std::string(set).find('='));
    EXPECT_NE(r.err.find(key), std::string::npos) << set << "\n" << r.err;
  }
}

} // namespace
} // namespace syncopt::design
