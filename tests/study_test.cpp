// syncopt study (issue 14): the statistics against values computed by hand, the sampler's
// distributions and designs, and the command: the same file for any thread count, a resumed
// study equal to an uninterrupted one, a known failure fraction found within its interval, and
// one sample re-run alone.

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <set>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/constraints/closed_form.hpp"
#include "syncopt/study/random.hpp"
#include "syncopt/study/runner.hpp"
#include "syncopt/study/sampling.hpp"
#include "syncopt/study/statistics.hpp"
#include "syncopt/tests/support/run_cli.hpp"
#include "syncopt/tests/support/svg_series.hpp"

namespace syncopt::study {
namespace {

// ---- statistics, by hand -------------------------------------------------------------------

TEST(StudyStatistics, WilsonIntervalMatchesTheFormulaByHand) {
  // 5 of 100, z = 1.959964: centre (0.05 + z^2/200) / (1 + z^2/100) = 0.0666471, half-width
  // z / (1 + z^2/100) sqrt(0.05 0.95 / 100 + z^2 / 40000) = 0.0451034 (tables: 0.0215 to 0.1118).
  const Interval i = wilson_interval(5, 100);
  EXPECT_NEAR(i.low, 0.0215437, 1e-6);
  EXPECT_NEAR(i.high, 0.1117505, 1e-6);
  // 0 of 10: the interval starts at 0 and ends at z^2/n / (1 + z^2/n) = 0.277533.
  const Interval none = wilson_interval(0, 10);
  EXPECT_NEAR(none.low, 0.0, 1e-12);
  EXPECT_NEAR(none.high, 0.2775328, 1e-6);
  const Interval all = wilson_interval(10, 10);
  EXPECT_NEAR(all.low, 1 - 0.2775328, 1e-6);
  EXPECT_NEAR(all.high, 1.0, 1e-12);
}

TEST(StudyStatistics, QuantilesAreHyndmanFanType7) {
  const std::vector<double> x = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10}; // x[(n - 1) p], linear between
  EXPECT_DOUBLE_EQ(quantile_of_sorted(x, 0.05), 1.45);
  EXPECT_DOUBLE_EQ(quantile_of_sorted(x, 0.5), 5.5);
  EXPECT_DOUBLE_EQ(quantile_of_sorted(x, 0.95), 9.55);
  EXPECT_DOUBLE_EQ(quantile_of_sorted(x, 0.99), 9.91);
  EXPECT_DOUBLE_EQ(quantile_of_sorted({4.0}, 0.99), 4.0);
  EXPECT_TRUE(std::isnan(quantile_of_sorted({}, 0.5)));
}

TEST(StudyStatistics, SpearmanOfHandExamples) {
  EXPECT_EQ(mid_ranks({10, 20, 20, 5}), (std::vector<double>{2, 3.5, 3.5, 1}));
  // No ties: rho = 1 - 6 sum d^2 / (n (n^2 - 1)) = 1 - 6 * 4 / 120 = 0.8.
  EXPECT_NEAR(spearman({1, 2, 3, 4, 5}, {2, 1, 4, 3, 5}), 0.8, 1e-12);
  EXPECT_NEAR(spearman({1, 2, 3, 4}, {1, 8, 27, 64}), 1.0, 1e-12); // monotone, not linear
  EXPECT_NEAR(spearman({1, 2, 3, 4}, {4, 3, 2, 1}), -1.0, 1e-12);
  EXPECT_TRUE(std::isnan(spearman({1, 2, 3}, {5, 5, 5})));
}

TEST(StudyRandom, NormalQuantileAgainstTabulatedValues) {
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-12);
  EXPECT_NEAR(normal_quantile(0.5), 0.0, 1e-15);
  EXPECT_NEAR(normal_quantile(1e-10), -6.361340902404056, 1e-9);
  for (double p : {1e-6, 0.01, 0.3}) EXPECT_NEAR(normal_quantile(p), -normal_quantile(1 - p), 1e-9 * std::abs(normal_quantile(p)));
  for (double p : {1e-8, 0.02, 0.2, 0.7, 0.99}) EXPECT_NEAR(normal_cdf(normal_quantile(p)), p, 1e-13 + 1e-12 * p);
}

TEST(StudyRandom, CounterBasedDrawsArePureAndUniform) {
  EXPECT_EQ(uniform_open(1, 12345, 3), uniform_open(1, 12345, 3));
  EXPECT_NE(uniform_open(1, 12345, 3), uniform_open(2, 12345, 3));
  EXPECT_NE(uniform_open(1, 12345, 3), uniform_open(1, 12346, 3));
  EXPECT_NE(uniform_open(1, 12345, 3), uniform_open(1, 12345, 4));
  const int n = 100000;
  double sum = 0, sum2 = 0;
  for (int k = 0; k < n; ++k) {
    const double u = uniform_open(7, static_cast<std::uint64_t>(k), 0);
    ASSERT_GT(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
  }
  EXPECT_NEAR(sum / n, 0.5, 5 * std::sqrt(1.0 / 12 / n));          // 5 standard errors
  EXPECT_NEAR(sum2 / n - (sum / n) * (sum / n), 1.0 / 12, 2e-3);
}

// ---- the sampler -----------------------------------------------------------------------------

model::Case paper_case() { return cases::load_case_file(cases::default_case_path()).gears.front(); }

StudyPlan plan_of(std::vector<std::string> vary, Sampling sampling, std::uint64_t samples) {
  StudyPlan p;
  p.samples = samples;
  p.sampling = sampling;
  for (const std::string& v : vary) p.keys.push_back(parse_uncertain_key(v));
  return p;
}

TEST(StudySampler, LatinHypercubeUsesEveryStratumOnce) {
  const std::uint64_t n = 200;
  const Sampler s(plan_of({"cone.angle_deg=uniform:5:9", "oil.temperature_c=uniform:-20:100"}, Sampling::LatinHypercube, n), paper_case());
  std::set<long> strata_angle, strata_oil;
  for (std::uint64_t k = 0; k < n; ++k) {
    const Sample x = s.sample(k);
    strata_angle.insert(static_cast<long>(std::floor((x.values[0] - 5) / 4 * n)));
    strata_oil.insert(static_cast<long>(std::floor((x.values[1] + 20) / 120 * n)));
  }
  EXPECT_EQ(strata_angle.size(), n);
  EXPECT_EQ(strata_oil.size(), n);
  EXPECT_EQ(*strata_angle.begin(), 0);
  EXPECT_EQ(*strata_angle.rbegin(), static_cast<long>(n - 1));
}

TEST(StudySampler, NormalHasTheCasesMeanAndStaysInTheAcceptedRange) {
  const model::Case c = paper_case();
  const std::uint64_t n = 20000;
  // A standard deviation as wide as the range (0, 1) is truncated hard; a wider one is refused.
  EXPECT_THROW(Sampler(plan_of({"cone.friction_dynamic=normal:5"}, Sampling::MonteCarlo, n), c), std::invalid_argument);
  const Sampler s(plan_of({"cone.angle_deg=normal:0.2", "cone.friction_dynamic=normal:1"}, Sampling::MonteCarlo, n), c);
  double sum = 0, sum2 = 0;
  for (std::uint64_t k = 0; k < n; ++k) {
    const Sample x = s.sample(k);
    sum += x.values[0];
    sum2 += x.values[0] * x.values[0];
    EXPECT_GT(x.values[1], 0.0); // friction's range is (0, 1): a standard deviation of 1 is truncated
    EXPECT_LT(x.values[1], 1.0);
    EXPECT_GE(x.alignment_rad, 0.0);
    EXPECT_LT(x.alignment_rad, 2 * model::kPi / c.chamfer.teeth);
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, s.nominal_value(0), 5 * 0.2 / std::sqrt(static_cast<double>(n)));
  EXPECT_NEAR(sd, 0.2, 0.01 * 0.2 * 5);
}

TEST(StudySampler, FullFactorialVisitsEveryCombinationOnce) {
  const Sampler s(plan_of({"cone.angle_deg=values:6,7,8", "chamfer.angle_deg=values:55,60"}, Sampling::FullFactorial, 1), paper_case());
  ASSERT_EQ(s.samples(), 6u);
  std::set<std::pair<double, double>> seen;
  for (std::uint64_t k = 0; k < 6; ++k) seen.insert({s.sample(k).values[0], s.sample(k).values[1]});
  EXPECT_EQ(seen.size(), 6u);
}

TEST(StudySampler, BadPlansNameTheKey) {
  const model::Case c = paper_case();
  auto message = [&](std::vector<std::string> vary, Sampling sampling = Sampling::MonteCarlo) {
    try {
      Sampler(plan_of(std::move(vary), sampling, 10), c);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({"cone.angle_degrees=normal:1"}).find("cone.angle_degrees: not a numeric key"), std::string::npos);
  EXPECT_NE(message({"cone.angle_deg=uniform:5:60"}).find("outside the key's accepted range"), std::string::npos);
  EXPECT_NE(message({"cone.angle_deg=normal:1"}, Sampling::FullFactorial).find("needs every key as values"), std::string::npos);
  EXPECT_NE(message({"cone.angle_deg=normal:1", "cone.angle_deg=normal:2"}).find("given twice"), std::string::npos);
  EXPECT_THROW(parse_uncertain_key("cone.angle_deg=normal:nan"), std::invalid_argument);
  EXPECT_THROW(parse_uncertain_key("cone.angle_deg=normal:-1"), std::invalid_argument);
  EXPECT_THROW(parse_uncertain_key("cone.angle_deg=uniform:9:5"), std::invalid_argument);
  EXPECT_THROW(parse_uncertain_key("cone.angle_deg=gamma:1"), std::invalid_argument);
  EXPECT_THROW(parse_uncertain_key("cone.angle_deg=values:6,,7"), std::invalid_argument);
}

// ---- the command -------------------------------------------------------------------------------

// Row `index` of a study.csv, split at its commas (the fields compared hold none).
std::vector<std::string> row_fields(const std::string& csv, int index) {
  const std::size_t at = csv.find("\n" + std::to_string(index) + ",");
  if (at == std::string::npos) return {};
  std::stringstream row(csv.substr(at + 1, csv.find('\n', at + 1) - at - 1));
  std::vector<std::string> fields;
  for (std::string f; std::getline(row, f, ',');) fields.push_back(f);
  return fields;
}

const std::string kStudy =
    "study --samples 120 --vary cone.friction_dynamic=normal:0.005 --vary operating.engine_speed_rpm=uniform:1500:5000 "
    "--vary cone.angle_deg=normal:0.3";

TEST(StudyCommand, SameFileForOneAndTwoThreads) {
  const auto dir = test::scratch_dir("study_threads");
  const test::CliResult one = test::run_cli("--threads 1 --json --out '" + (dir / "one").string() + "' " + kStudy, dir);
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const test::CliResult two = test::run_cli("--threads 2 --json --out '" + (dir / "two").string() + "' " + kStudy, dir);
  ASSERT_EQ(two.exit_code, 0) << two.err;
  const std::string a = test::read_text(dir / "one" / "study.csv"), b = test::read_text(dir / "two" / "study.csv");
  EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 121);
  EXPECT_EQ(a, b);
  auto summary = [](const std::string& json) {
    auto j = nlohmann::json::parse(json);
    EXPECT_EQ(j.at("ranks"), 1);
    j.erase("provenance");
    j.erase("threads");
    j.erase("csv");
    j.erase("timing");
    return j.dump();
  };
  EXPECT_EQ(nlohmann::json::parse(two.out).at("threads"), 2);
  EXPECT_EQ(summary(one.out), summary(two.out));
}

TEST(StudyCommand, ResumedStudyEqualsAnUninterruptedOne) {
  const auto dir = test::scratch_dir("study_resume");
  const test::CliResult whole = test::run_cli("--threads 2 --json --out '" + (dir / "whole").string() + "' " + kStudy, dir);
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  const std::string full = test::read_text(dir / "whole" / "study.csv");
  // A killed run: the file ends part-way through a row.
  std::filesystem::create_directories(dir / "cut");
  test::write_text(dir / "cut" / "study.csv", full.substr(0, full.size() * 3 / 5));
  // The killed run had written its fingerprint before its first row.
  std::filesystem::copy_file(dir / "whole" / "study.fingerprint", dir / "cut" / "study.fingerprint");
  const test::CliResult resumed = test::run_cli("--threads 2 --json --out '" + (dir / "cut").string() + "' " + kStudy + " --resume", dir);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(test::read_text(dir / "cut" / "study.csv"), full);
  auto j = nlohmann::json::parse(resumed.out), w = nlohmann::json::parse(whole.out);
  EXPECT_LT(j.at("samples_run_now").get<int>(), 120);
  {  // In words: what it resumed from and what this run added (issue 40 section 6).
    std::filesystem::create_directories(dir / "cut_text");
    test::write_text(dir / "cut_text" / "study.csv", full.substr(0, full.size() * 3 / 5));
    std::filesystem::copy_file(dir / "whole" / "study.fingerprint", dir / "cut_text" / "study.fingerprint");
    const test::CliResult said = test::run_cli("--threads 2 --out '" + (dir / "cut_text").string() + "' " + kStudy + " --resume", dir);
    ASSERT_EQ(said.exit_code, 0) << said.err;
    const int now = j.at("samples_run_now").get<int>();
    EXPECT_NE(said.out.find("  resumed from " + (dir / "cut_text" / "study.csv").string() + ": " + std::to_string(120 - now) +
                            " samples were there, " + std::to_string(now) + " run now\n"),
              std::string::npos)
        << said.out.substr(0, 600);
  }
  for (auto* x : {&j, &w}) x->erase("provenance"), x->erase("csv"), x->erase("samples_run_now"), x->erase("timing");
  EXPECT_EQ(j.dump(), w.dump());
  // Another study's file is refused, and a finished directory is not overwritten.
  const test::CliResult other = test::run_cli("--out '" + (dir / "cut").string() + "' " + kStudy + " --seed 2 --resume", dir);
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find("seed 1 in the file's study, 2 in this command"), std::string::npos) << other.err;
  const test::CliResult again = test::run_cli("--out '" + (dir / "cut").string() + "' " + kStudy, dir);
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_EQ(test::read_text(dir / "cut" / "study.csv"), full);
}

TEST(StudyCommand, FindsAKnownFailureFractionWithinItsInterval) {
  // No breakaway when P_IN A_S <= F_d0 + F_c (model.md section 2): with P_IN uniform over
  // [3, 5] bar, the fraction (P* - 3) / 2 with P* = (F_d0 + F_c) / A_S.
  const model::Case c = paper_case();
  const double p_star_bar = (c.detent.force_n + c.losses.coulomb_force_n) / c.actuator.piston_area_m2() / 1e5;
  ASSERT_GT(p_star_bar, 3.0);
  ASSERT_LT(p_star_bar, 5.0);
  const double expected = (p_star_bar - 3.0) / 2.0;
  const auto dir = test::scratch_dir("study_fraction");
  const test::CliResult r =
      test::run_cli("--json --out '" + (dir / "s").string() + "' study --samples 400 --vary actuator.supply_pressure_bar=uniform:3:5", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  bool found = false;
  for (const auto& o : j.at("outcomes")) {
    if (o.at("outcome") != "no_breakaway") continue;
    found = true;
    EXPECT_LE(o.at("interval_95")[0].get<double>(), expected) << o.dump();
    EXPECT_GE(o.at("interval_95")[1].get<double>(), expected) << o.dump();
  }
  EXPECT_TRUE(found);
  // The supply pressure drives the failure: the only key, strongly and negatively.
  EXPECT_LT(j.at("influences")[0].at("failure_rank_correlation").get<double>(), -0.5);
}

TEST(StudyCommand, OneSampleRerunAloneGivesItsRow) {
  const auto dir = test::scratch_dir("study_sample");
  ASSERT_EQ(test::run_cli("--out '" + (dir / "s").string() + "' " + kStudy, dir).exit_code, 0);
  const test::CliResult sample = test::run_cli(kStudy + " --sample 17", dir);
  ASSERT_EQ(sample.exit_code, 0) << sample.err;
  test::write_text(dir / "sample17.toml", sample.out);
  const test::CliResult sim = test::run_cli("--case '" + (dir / "sample17.toml").string() + "' --json simulate", dir);
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  const auto j = nlohmann::json::parse(sim.out);
  const std::vector<std::string> fields = row_fields(test::read_text(dir / "s" / "study.csv"), 17);
  ASSERT_GE(fields.size(), 9u);
  EXPECT_EQ(fields[5], j.at("outcome").get<std::string>());
  if (j.at("outcome") == "engaged") {
    char buffer[32];
    const double total = j.at("total_time_s").get<double>();
    const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, total);
    EXPECT_EQ(fields[8], std::string(buffer, end)); // bit for bit
  }
}

// Each figure draws what its legend names: the time distribution, a failed fraction per key,
// and the scatter of the keys that drive failure, engaged and failed apart.
TEST(StudyCommand, FiguresDrawEverySeriesTheyName) {
  const auto dir = test::scratch_dir("study_figures");
  const test::CliResult r = test::run_cli("--out '" + (dir / "s").string() +
                                              "' study --samples 300 --vary actuator.supply_pressure_bar=uniform:3:6 --vary cone.angle_deg=normal:0.3",
                                          dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  if (r.err.find("gnuplot") != std::string::npos && !std::filesystem::exists(dir / "s" / "engagement_time.svg"))
    GTEST_SKIP() << "no gnuplot: " << r.err;
  auto series = [&](const std::string& name) { return test::svg_series(test::read_text(dir / "s" / name)); };
  const auto time = series("engagement_time.svg");
  const test::SvgSeries* histogram = test::series_titled(time, "samples per bin");
  const test::SvgSeries* cdf = test::series_titled(time, "cumulative distribution");
  ASSERT_TRUE(histogram && cdf);
  EXPECT_GT(histogram->subpaths, 10);
  EXPECT_GT(cdf->longest_subpath, 100);
  const auto by_key = series("failure_by_key.svg");
  ASSERT_EQ(std::count_if(by_key.begin(), by_key.end(), [](const test::SvgSeries& x) { return x.title == "failed"; }), 2);
  for (const auto& x : by_key) EXPECT_TRUE(x.visible_stroke) << x.title;
  // The scatter's markers, counted by colour over its panels (multiplot groups nest per panel).
  const std::string scatter = test::read_text(dir / "s" / "scatter_matrix.svg");
  auto markers = [&](const std::string& colour) {
    int n = 0;
    for (std::size_t at = scatter.find("<use"); at != std::string::npos; at = scatter.find("<use", at + 1))
      n += scatter.substr(at, scatter.find('>', at) - at).find(colour) != std::string::npos;
    return n;
  };
  EXPECT_NE(scatter.find("<text>engaged</text>"), std::string::npos);
  EXPECT_NE(scatter.find("<text>failed</text>"), std::string::npos);
  // Blue and vermillion (Okabe-Ito), which readers with any colour vision tell apart.
  EXPECT_GT(markers("rgb(  0, 114, 178)"), 100); // engaged
  EXPECT_GT(markers("rgb(213,  94,   0)"), 20);  // failed: about a seventh do not break away below 3.4 bar
  EXPECT_TRUE(std::filesystem::exists(dir / "s" / "scatter_matrix.png"));
}

// --margins: each sample's closed-form margins, as `check` computes them for that design; the
// summary counts those below zero.
TEST(StudyCommand, MarginsAreTheConstraintModulesOwn) {
  const auto dir = test::scratch_dir("study_margins");
  const test::CliResult r = test::run_cli("--json --out '" + (dir / "s").string() +
                                              "' study --samples 200 --margins --vary cone.friction_static=normal:0.008 --vary cone.angle_deg=normal:0.3",
                                          dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = test::read_text(dir / "s" / "study.csv");
  ASSERT_NE(csv.find(",cone_lock_margin,blocking_margin,geometry_margin,package_margin,cone_pressure_margin,feasible,cause\n"), std::string::npos);
  // Sample 0 by hand: its case through the constraint modules.
  const test::CliResult sample = test::run_cli("study --samples 200 --margins --vary cone.friction_static=normal:0.008 "
                                               "--vary cone.angle_deg=normal:0.3 --sample 0", dir);
  ASSERT_EQ(sample.exit_code, 0) << sample.err;
  const model::Case c = cases::load_case_text(sample.out, "sample 0").gears.front();
  char buffer[32];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, constraints::cone_lock(c).margin);
  const std::vector<std::string> row0 = row_fields(csv, 0);
  ASSERT_GE(row0.size(), 12u);
  EXPECT_EQ(row0[11], std::string(buffer, end)); // cone_lock_margin, bit for bit
  // The summary's count of cone_lock margins below zero is the file's.
  int below = 0, shifts = 0;
  for (int k = 0; k < 200; ++k) {
    const std::vector<std::string> f = row_fields(csv, k);
    if (f.at(4) == "rejected_sample") continue;
    ++shifts;
    below += std::stod(f.at(11)) < 0;
  }
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("margins")[0].at("constraint"), "cone_lock");
  EXPECT_EQ(j.at("margins")[0].at("below_zero").get<int>(), below);
  EXPECT_GT(below, 0);
  EXPECT_LT(below, shifts);
}

// A sample is feasible when it engages and every design-only constraint holds its required margin:
// checked against the constraint modules applied to each sample's own case, and the summary's
// counts against the file. Samples whose cone locks engage in the simulation but are not feasible.
TEST(StudyCommand, FeasibleIsEngagedWithEveryDesignMarginAndTheSummaryLeadsWithIt) {
  const auto dir = test::scratch_dir("study_feasible");
  const std::string plan = "study --samples 200 --vary cone.friction_static=normal:0.008 --vary cone.angle_deg=normal:0.3";
  const test::CliResult r = test::run_cli("--json --out '" + (dir / "s").string() + "' " + plan, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = test::read_text(dir / "s" / "study.csv");
  ASSERT_NE(csv.find(",peak_sleeve_force_n,feasible,cause\n"), std::string::npos);
  int feasible = 0, engaged_infeasible = 0, locked_engaged = 0;
  for (int k = 0; k < 200; ++k) {
    const std::vector<std::string> f = row_fields(csv, k);
    ASSERT_GE(f.size(), 12u); // an empty cause may end the row
    const bool engaged = f.at(4) == "engaged", in_file = f.at(11) == "1";
    feasible += in_file;
    engaged_infeasible += engaged && !in_file;
    if (k >= 24 || f.at(4) == "rejected_sample") continue; // the first 24 designs by hand: each case through the modules
    const test::CliResult sample = test::run_cli(plan + " --sample " + std::to_string(k), dir);
    ASSERT_EQ(sample.exit_code, 0) << sample.err;
    const model::Case c = cases::load_case_text(sample.out, "sample").gears.front();
    const bool lock_ok = constraints::cone_lock(c).margin >= 0;
    const bool by_hand = engaged && lock_ok && constraints::blocking(c).margin >= 0 && constraints::geometry(c).margin >= 0 &&
                         constraints::package(c).margin >= 0 && constraints::cone_pressure(c).margin >= 0;
    EXPECT_EQ(in_file, by_hand) << "sample " << k;
    locked_engaged += engaged && !lock_ok;
  }
  EXPECT_GT(locked_engaged, 0) << "the plan should lock some cones among the first samples";
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("feasible").at("count").get<int>(), feasible);
  EXPECT_EQ(j.at("feasible").at("engaged_infeasible").get<int>(), engaged_infeasible);
  EXPECT_NEAR(j.at("feasible").at("fraction").get<double>(), feasible / 200.0, 1e-12);
  EXPECT_EQ(j.at("feasible").at("constraints"), (nlohmann::json{"cone_lock", "blocking", "geometry", "package", "cone_pressure"}));
  const std::string text = test::read_text(dir / "s" / "summary.txt");
  EXPECT_NE(text.find("feasible: " + std::to_string(feasible) + " of 200 samples"), std::string::npos) << text;
  EXPECT_LT(text.find("feasible: "), text.find("simulated outcome")) << "the verdict leads";
}

TEST(StudyCommand, BadOptionsExitTwoWithNothingWritten) {
  const auto dir = test::scratch_dir("study_bad");
  for (const std::string& args : {std::string("study --samples 10 --vary cone.angle_deg=normal:0"),
                                  std::string("study --samples 0 --vary cone.angle_deg=normal:1"),
                                  std::string("study --samples 10 --vary cone.angle_deg=normal:1 --alignment nan"),
                                  std::string("study --samples 10 --vary operating.alignment_rad=normal:0.1"),
                                  std::string("study --samples 10 --vary cone.angle_deg=normal:1 --sample 10")}) {
    const test::CliResult r = test::run_cli("--out '" + (dir / "never").string() + "' " + args, dir);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "never" / "study.csv")) << args;
  }
}

} // namespace
} // namespace syncopt::study
