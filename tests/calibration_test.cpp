// Calibration to measured traces (calibration/, `syncopt calibrate`, `syncopt validate`):
// synthetic truth simulated with known values and seeded noise, fitted from a start 25-30 % off;
// the intervals' coverage over 40 seeds; identifiability flags; every bad trace refused.

#include <cmath>
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <sys/wait.h>
#include <unistd.h>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <gtest/gtest.h>

#include "syncopt/calibration/calibration.hpp"
#include "syncopt/calibration/synthetic_trace.hpp"
#include "syncopt/cases/case_loader.hpp"
#include "syncopt/common/text.hpp"
#include "syncopt/tests/support/child_process.hpp"
#include "syncopt/tests/support/run_cli.hpp"

namespace syncopt {
namespace {

namespace fs = std::filesystem;
using calibration::Channel;

const fs::path kPaperCase = fs::path(SYNCOPT_CASES_DIR) / "paper_4th_gear.toml";
// A constant drag: its magnitude is the drag scale the fit recovers beside the friction and hydraulics.
const std::vector<std::string> kConstantDrag = {"drag.model=constant", "operating.initial_slip_rad_s=-82.27"};
const std::vector<std::string> kFourKeys = {"cone.friction_dynamic", "actuator.apply_orifice_diameter_mm", "actuator.solenoid_delay_ms",
                                            "drag.constant_nm"};
const std::vector<double> kTruth = {0.10, 1.2, 10.0, 2.0};
const std::vector<Channel> kThreeChannels = {Channel::SleevePosition, Channel::P1, Channel::Slip};

double noise_sd(Channel c) {
  switch (c) {
    case Channel::SleevePosition: return 2e-5; // 20 um: a linear transducer's
    case Channel::P1:
    case Channel::P2: return 5e3;              // 0.05 bar
    case Channel::Slip:
    case Channel::GearSpeed: return 0.5;       // rad/s
    case Channel::SleeveForce: return 5.0;
  }
  return 1;
}

std::vector<std::string> with_values(std::vector<std::string> sets, const std::vector<std::string>& keys, const std::vector<double>& values) {
  for (std::size_t j = 0; j < keys.size(); ++j) sets.push_back(keys[j] + "=" + common::shortest_number(values[j]));
  return sets;
}

// The engagement of the case with `sets` as a rig at `rate_hz` would record it, with noise_sd()
// on each channel (calibration/synthetic_trace); `rig_offset_s` added to the time column.
std::string synthetic_trace(const std::vector<std::string>& sets, unsigned seed, const std::vector<Channel>& channels,
                            double rig_offset_s = 0, double rate_hz = 1000) {
  const cases::CaseSet set = cases::load_case_file(kPaperCase, sets);
  calibration::SyntheticTraceOptions options;
  for (Channel ch : channels) options.noise_sd[ch] = noise_sd(ch);
  options.seed = seed;
  options.rate_hz = rate_hz;
  options.rig_offset_s = rig_offset_s;
  return calibration::synthetic_trace_csv(set.gear(set.default_gear), channels, options);
}

struct TraceSpec {
  std::string csv;
  std::vector<std::string> overrides; // the trace's operating point
  bool give_noise = true;
  std::string extra;                  // more manifest lines for its [[trace]]
};

TraceSpec trace_of(std::string csv, std::vector<std::string> overrides = {}, bool give_noise = true, std::string extra = "") {
  return {std::move(csv), std::move(overrides), give_noise, std::move(extra)};
}

std::string manifest_of(const std::vector<TraceSpec>& traces, const std::vector<Channel>& channels) {
  std::ostringstream m;
  for (std::size_t i = 0; i < traces.size(); ++i) {
    m << "[[trace]]\nfile = \"trace" << i + 1 << ".csv\"\n";
    if (!traces[i].overrides.empty()) {
      m << "set = [";
      for (std::size_t k = 0; k < traces[i].overrides.size(); ++k) m << (k ? ", " : "") << "\"" << traces[i].overrides[k] << "\"";
      m << "]\n";
    }
    if (traces[i].give_noise) {
      m << "noise = { ";
      for (std::size_t k = 0; k < channels.size(); ++k)
        m << (k ? ", " : "") << common::name_of(channels[k]) << " = " << common::shortest_number(noise_sd(channels[k]));
      m << " }\n";
    }
    m << traces[i].extra;
  }
  return m.str();
}

fs::path write_manifest(const fs::path& dir, const std::vector<TraceSpec>& traces, const std::vector<Channel>& channels) {
  for (std::size_t i = 0; i < traces.size(); ++i) test::write_text(dir / ("trace" + std::to_string(i + 1) + ".csv"), traces[i].csv);
  test::write_text(dir / "manifest.toml", manifest_of(traces, channels));
  return dir / "manifest.toml";
}

calibration::CalibrationResult fit(const fs::path& dir, const std::vector<TraceSpec>& traces, const std::vector<Channel>& channels,
                                   const std::vector<std::string>& keys, const std::vector<double>& start) {
  const fs::path manifest = write_manifest(dir, traces, channels);
  const calibration::Calibration cal(cases::CaseSource::from_file(kPaperCase), with_values(kConstantDrag, keys, start),
                                     calibration::read_manifest(manifest));
  calibration::CalibrationOptions options;
  for (const std::string& k : keys) options.fit.push_back(calibration::parse_fit_key(k));
  options.solver.threads = 2;
  return cal.calibrate(options);
}

std::string warnings_of(const calibration::CalibrationResult& r) {
  std::string all;
  for (const auto& w : r.warnings) all += w + "\n";
  return all.empty() ? "no warnings" : all;
}

bool covers(const calibration::FittedValue& v, double truth) { return v.low95 <= truth && truth <= v.high95; }
// One seed's fit: within 3 standard errors (noise fails it 0.3 % of the time per value; the 95 %
// intervals' own rate is the coverage test's).
bool near_truth(const calibration::FittedValue& v, double truth) { return std::abs(v.value - truth) <= 3 * v.standard_error; }

bool any_warning_has(const calibration::CalibrationResult& r, const std::string& text) {
  for (const auto& w : r.warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

TEST(Calibration, RecoversFourValuesFromAStartUpTo30PercentOffWithinThreeStandardErrors) {
  const fs::path dir = test::scratch_dir("calibration_recovery");
  const std::string csv = synthetic_trace(with_values(kConstantDrag, kFourKeys, kTruth), 1, kThreeChannels);
  const std::vector<double> start = {0.075, 1.5, 13.0, 2.6}; // -25 %, +25 %, +30 %, +30 %
  const auto r = fit(dir, {trace_of(csv)}, kThreeChannels, kFourKeys, start);
  ASSERT_EQ(r.status, optim::FitStatus::Converged) << r.message;
  ASSERT_EQ(r.values.size(), 4u);
  for (std::size_t j = 0; j < 4; ++j) {
    const auto& v = r.values[j];
    EXPECT_TRUE(near_truth(v, kTruth[j])) << v.key << " = " << v.value << " +- " << v.standard_error << ", truth " << kTruth[j];
    EXPECT_LT(v.standard_error, 0.02 * kTruth[j]) << v.key; // 3 channels at 1 kHz pin each to 2 %
    EXPECT_DOUBLE_EQ(v.start, start[j]);
  }
  EXPECT_FALSE(any_warning_has(r, "at a bound")) << warnings_of(r);
  EXPECT_FALSE(any_warning_has(r, "near-singular")) << warnings_of(r);
  // Noise given truly: the residual variance is one (chi-square of ~360 dof: within 20 %).
  EXPECT_NEAR(r.residual_variance, 1.0, 0.2);
  ASSERT_EQ(r.traces.size(), 1u);
  for (const auto& c : r.traces[0].channels) EXPECT_NEAR(c.rms / noise_sd(c.channel), 1.0, 0.2) << common::name_of(c.channel);
}

TEST(Calibration, IntervalsCoverTheTruth90To99PercentOfTheTimeOver40Seeds) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "160 fits: the release suite runs it";
#endif
  const fs::path dir = test::scratch_dir("calibration_coverage");
  const std::vector<double> start = {0.105, 1.26, 10.5, 2.1}; // 5 % off: the far start is the test above
  int covered = 0, total = 0;
  for (unsigned seed = 100; seed < 140; ++seed) {
    const std::string csv = synthetic_trace(with_values(kConstantDrag, kFourKeys, kTruth), seed, kThreeChannels);
    const auto r = fit(dir, {trace_of(csv)}, kThreeChannels, kFourKeys, start);
    ASSERT_EQ(r.status, optim::FitStatus::Converged) << "seed " << seed << ": " << r.message;
    for (std::size_t j = 0; j < 4; ++j) {
      covered += covers(r.values[j], kTruth[j]) ? 1 : 0;
      ++total;
    }
  }
  // 95 % intervals over 160 (seed, value) pairs: binomial sd 1.7 %; the bound is the issue's.
  const double coverage = static_cast<double>(covered) / total;
  RecordProperty("coverage", std::to_string(covered) + " of " + std::to_string(total));
  std::cout << "coverage: " << covered << " of " << total << "\n";
  EXPECT_GE(coverage, 0.90) << covered << " of " << total;
  EXPECT_LE(coverage, 0.99) << covered << " of " << total;
}

TEST(Calibration, TwoTracesAtTwoOilTemperaturesNarrowEveryIntervalAgainstEitherAlone) {
  const fs::path dir = test::scratch_dir("calibration_two_traces");
  const std::vector<std::string> hot = {"oil.temperature_c=80"};
  std::vector<std::string> hot_truth = with_values(kConstantDrag, kFourKeys, kTruth);
  hot_truth.insert(hot_truth.end(), hot.begin(), hot.end());
  const TraceSpec warm = trace_of(synthetic_trace(with_values(kConstantDrag, kFourKeys, kTruth), 7, kThreeChannels));
  const TraceSpec hot_trace = trace_of(synthetic_trace(hot_truth, 8, kThreeChannels), hot);
  const auto both = fit(dir, {warm, hot_trace}, kThreeChannels, kFourKeys, kTruth);
  const auto only_warm = fit(dir, {warm}, kThreeChannels, kFourKeys, kTruth);
  const auto only_hot = fit(dir, {hot_trace}, kThreeChannels, kFourKeys, kTruth);
  ASSERT_EQ(both.status, optim::FitStatus::Converged);
  for (std::size_t j = 0; j < kFourKeys.size(); ++j) {
    EXPECT_LT(both.values[j].standard_error, only_warm.values[j].standard_error) << kFourKeys[j];
    EXPECT_LT(both.values[j].standard_error, only_hot.values[j].standard_error) << kFourKeys[j];
    EXPECT_TRUE(near_truth(both.values[j], kTruth[j])) << kFourKeys[j];
  }
  ASSERT_EQ(both.traces.size(), 2u);
}

// Issue 36 item 6: the true dynamic friction 0.112 lies beyond the case's static friction 0.11
// (dynamic <= static). The fit stopped on that relation, said converged, and blamed the traces
// ("nothing in these traces responds to" all three values, no interval for any).
TEST(Calibration, AValueARelationStopsIsAtABoundNamingTheKeyThatFreesIt) {
  const fs::path dir = test::scratch_dir("calibration_relation");
  const std::vector<std::string> keys = {"cone.friction_dynamic", "actuator.apply_orifice_diameter_mm", "actuator.solenoid_delay_ms"};
  const std::vector<double> truth = {0.112, 1.2, 10.0};
  std::vector<std::string> truth_sets = with_values(kConstantDrag, keys, truth);
  truth_sets.push_back("cone.friction_static=0.15");
  const TraceSpec trace = trace_of(synthetic_trace(truth_sets, 71, kThreeChannels));
  const auto capped = fit(dir, {trace}, kThreeChannels, keys, {0.10, 1.3, 11.0});
  ASSERT_EQ(capped.values.size(), 3u);
  const calibration::FittedValue& mu = capped.values[0];
  EXPECT_TRUE(mu.at_bound) << warnings_of(capped);
  EXPECT_NEAR(mu.value, 0.11, 1e-6);
  EXPECT_NEAR(mu.upper, 0.11, 1e-9) << "the relation is the fit's bound";
  EXPECT_NE(mu.stopping_relation().find("static friction"), std::string::npos) << mu.stopping_relation();
  EXPECT_EQ(mu.stopping_relation_key(), "cone.friction_static");
  EXPECT_FALSE(capped.estimates()) << "a value stopped at a bound is no estimate: calibrate exits 1";
  EXPECT_TRUE(any_warning_has(capped, "set cone.friction_static to free it")) << warnings_of(capped);
  EXPECT_FALSE(any_warning_has(capped, "nothing in these traces responds to")) << warnings_of(capped);
  for (std::size_t j = 1; j < 3; ++j) EXPECT_TRUE(std::isfinite(capped.values[j].standard_error)) << keys[j] << "\n" << warnings_of(capped);

  // Freed, the same fit recovers all three inside their intervals.
  const fs::path manifest = write_manifest(dir, {trace}, kThreeChannels);
  std::vector<std::string> start = with_values(kConstantDrag, keys, {0.10, 1.3, 11.0});
  start.push_back("cone.friction_static=0.15");
  const calibration::Calibration cal(cases::CaseSource::from_file(kPaperCase), start, calibration::read_manifest(manifest));
  calibration::CalibrationOptions options;
  for (const std::string& k : keys) options.fit.push_back(calibration::parse_fit_key(k));
  options.solver.threads = 2;
  const auto freed = cal.calibrate(options);
  EXPECT_TRUE(freed.estimates()) << warnings_of(freed);
  for (std::size_t j = 0; j < 3; ++j) EXPECT_TRUE(near_truth(freed.values[j], truth[j])) << keys[j] << " " << freed.values[j].value;
}

// Issue 36 item 6 (validate) and 15: a manifest without tolerances was "within tolerance" at
// 27 x the noise, its JSON showed noise_sd null beside the manifest's noise, and a simulated
// shift that does not engage (no_breakaway) passed.
TEST(Calibration, ValidateWithoutTolerancesSaysSoComparesTheRmsWithTheNoiseAndFailsAShiftThatDoesNotEngage) {
  const fs::path dir = test::scratch_dir("calibration_no_tolerance");
  const std::string csv = synthetic_trace(with_values(kConstantDrag, {"cone.friction_dynamic"}, {0.08}), 81, kThreeChannels);
  const fs::path manifest = write_manifest(dir, {trace_of(csv, kConstantDrag)}, kThreeChannels);
  const auto json = test::run_cli("--json validate --traces '" + manifest.string() + "'", dir);
  ASSERT_EQ(json.exit_code, 0) << json.err << "nothing to be outside of, and the shift engages";
  const nlohmann::json j = nlohmann::json::parse(json.out);
  EXPECT_TRUE(j.at("within_tolerance").is_null());
  EXPECT_FALSE(j.at("tolerance_given").get<bool>());
  double worst = 0;
  for (const auto& c : j.at("traces")[0].at("channels")) {
    ASSERT_FALSE(c.at("noise_sd").is_null()) << c.dump();
    EXPECT_FALSE(c.at("noise_estimated").get<bool>());
    worst = std::max(worst, c.at("rms_over_noise").get<double>());
  }
  EXPECT_GT(worst, 3.0) << "the friction is 20 % off: far above the noise";
  const auto text = test::run_cli("validate --traces '" + manifest.string() + "'", dir);
  EXPECT_NE(text.out.find("no tolerance given"), std::string::npos) << text.out;
  EXPECT_EQ(text.out.find("within the manifest's tolerances"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("x the noise"), std::string::npos) << text.out;
  const auto stuck = test::run_cli("--set actuator.supply_pressure_bar=0.5 validate --traces '" + manifest.string() + "'", dir);
  EXPECT_EQ(stuck.exit_code, 1) << stuck.out << stuck.err;
  EXPECT_NE(stuck.out.find("DOES NOT ENGAGE"), std::string::npos) << stuck.out;
}

TEST(Calibration, SupplyPressureAndPistonDiameterFromThePositionAloneAreFlagged) {
  const fs::path dir = test::scratch_dir("calibration_pair");
  const std::vector<Channel> position = {Channel::SleevePosition};
  const std::vector<std::string> keys = {"actuator.supply_pressure_bar", "actuator.piston_diameter_mm"};
  const std::string csv = synthetic_trace(kConstantDrag, 3, position);
  const auto r = fit(dir, {trace_of(csv)}, position, keys, {20.0, 15.0});
  EXPECT_TRUE(any_warning_has(r, "actuator.supply_pressure_bar and actuator.piston_diameter_mm cannot be told apart")) << warnings_of(r);
  EXPECT_GT(std::abs(r.correlation(0, 1)), 0.95);
}

// One shift sees the drag alone only over the 19 ms before cone contact, and then the cone
// torque less the drag: the two are nearly one unknown, and said to be. (A second line pressure
// does not separate them well either: the drag is the cone torque's intercept at zero force,
// far outside 14-20 bar; correlation 0.989 with both. A coast-down trace before the command would.)
TEST(Calibration, FrictionAndDragFromOneShiftAreFlaggedYetFoundWithinThreeStandardErrors) {
  const fs::path dir = test::scratch_dir("calibration_friction_drag");
  const std::vector<std::string> keys = {"cone.friction_dynamic", "drag.constant_nm"};
  const std::vector<double> truth = {0.1, 2.0};
  const TraceSpec nominal = trace_of(synthetic_trace(with_values(kConstantDrag, keys, truth), 11, kThreeChannels));
  const auto one = fit(dir, {nominal}, kThreeChannels, keys, {0.09, 2.4});
  EXPECT_TRUE(any_warning_has(one, "cone.friction_dynamic and drag.constant_nm cannot be told apart")) << warnings_of(one);
  EXPECT_GT(one.correlation(0, 1), 0.95);
  for (std::size_t j = 0; j < keys.size(); ++j) EXPECT_TRUE(near_truth(one.values[j], truth[j])) << keys[j];
}

// Both orifices from the sleeve's position alone act as one (how fast the sleeve moves); the two
// chambers' pressures tell them apart.
TEST(Calibration, TooFewChannelsAreFlaggedAndTheChambersPressuresSeparateTheOrifices) {
  const fs::path dir = test::scratch_dir("calibration_channels");
  const std::vector<std::string> keys = {"actuator.apply_orifice_diameter_mm", "actuator.vent_orifice_diameter_mm"};
  const std::vector<Channel> position = {Channel::SleevePosition};
  const std::vector<Channel> with_pressures = {Channel::SleevePosition, Channel::P1, Channel::P2};
  const auto few = fit(dir, {trace_of(synthetic_trace(kConstantDrag, 51, position))}, position, keys, {1.3, 1.1});
  EXPECT_TRUE(any_warning_has(few, "cannot be told apart") || any_warning_has(few, "poorly determined") || any_warning_has(few, "near-singular"))
      << warnings_of(few);
  const auto enough = fit(dir, {trace_of(synthetic_trace(kConstantDrag, 52, with_pressures))}, with_pressures, keys, {1.3, 1.1});
  EXPECT_TRUE(enough.warnings.empty()) << warnings_of(enough);
  for (std::size_t j = 0; j < keys.size(); ++j) {
    EXPECT_TRUE(near_truth(enough.values[j], 1.2)) << keys[j];
    EXPECT_LT(enough.values[j].standard_error, 0.1 * few.values[j].standard_error) << keys[j];
  }
}

// Five spikes of 2 mm in the position (a loose connector): least squares bends toward them, a
// Cauchy loss at 3 standard deviations does not.
TEST(Calibration, ARobustLossKeepsOutliersFromBiasingTheFit) {
  const fs::path dir = test::scratch_dir("calibration_outliers");
  const std::vector<std::string> keys = {"cone.friction_dynamic", "actuator.solenoid_delay_ms"};
  std::istringstream in(synthetic_trace(kConstantDrag, 61, kThreeChannels));
  std::string csv, line;
  for (int k = 0; std::getline(in, line); ++k) {
    if (k > 0 && k % 23 == 0 && k < 120) { // position is the second column
      const std::size_t a = line.find(','), b = line.find(',', a + 1);
      line = line.substr(0, a + 1) + common::shortest_number(std::stod(line.substr(a + 1, b - a - 1)) + 2e-3) + line.substr(b);
    }
    csv += line + "\n";
  }
  const fs::path manifest = write_manifest(dir, {trace_of(csv)}, kThreeChannels);
  const calibration::Calibration cal(cases::CaseSource::from_file(kPaperCase), with_values(kConstantDrag, keys, {0.095, 11.0}),
                                     calibration::read_manifest(manifest));
  calibration::CalibrationOptions options;
  for (const auto& k : keys) options.fit.push_back(calibration::parse_fit_key(k));
  const auto plain_fit = cal.calibrate(options);
  options.solver.loss = optim::RobustLoss::Cauchy;
  options.solver.loss_scale = 3;
  const auto robust = cal.calibrate(options);
  ASSERT_EQ(robust.status, optim::FitStatus::Converged) << robust.message;
  const std::vector<double> truth = {0.1, 10.0};
  for (std::size_t j = 0; j < keys.size(); ++j) {
    EXPECT_LT(std::abs(robust.values[j].value - truth[j]), std::abs(plain_fit.values[j].value - truth[j])) << keys[j];
    EXPECT_LT(std::abs(robust.values[j].value - truth[j]), 0.01 * truth[j]) << keys[j];
  }
  EXPECT_TRUE(any_warning_has(plain_fit, "times the noise the manifest gives")) << warnings_of(plain_fit); // the spikes show
}

// Friction and drag act only once the cone touches: a trace cut before cone contact cannot see them.
TEST(Calibration, AValueNothingMeasuredRespondsToIsFlagged) {
  const fs::path dir = test::scratch_dir("calibration_unseen");
  const std::string csv = synthetic_trace(kConstantDrag, 5, kThreeChannels, 0, 2000);
  const auto r = fit(dir, {trace_of(csv, {}, true, "end_ms = 15.0\n")}, kThreeChannels, {"cone.friction_dynamic", "actuator.apply_orifice_diameter_mm"},
                     {0.1, 1.2});
  EXPECT_TRUE(any_warning_has(r, "nothing in these traces responds to cone.friction_dynamic")) << warnings_of(r);
  EXPECT_FALSE(any_warning_has(r, "responds to actuator.apply_orifice_diameter_mm")) << warnings_of(r);
  // Issue 36 items 6 and 11: the one unseen value keeps the other's interval, and its
  // correlations are unknown (NaN, null in JSON), not the identity's "uncorrelated".
  EXPECT_FALSE(std::isfinite(r.values[0].standard_error));
  EXPECT_TRUE(std::isfinite(r.values[1].standard_error));
  ASSERT_EQ(r.correlation.rows(), 2);
  EXPECT_TRUE(std::isnan(r.correlation(0, 1)));
  EXPECT_NEAR(r.correlation(1, 1), 1.0, 1e-12);
}

// No noise given: a first fit with a guess, the standard deviations from its residuals, a second fit.
TEST(Calibration, NoiseNotGivenIsEstimatedFromTheResidualsAndTheValuesStillFound) {
  const fs::path dir = test::scratch_dir("calibration_noise");
  const std::string csv = synthetic_trace(with_values(kConstantDrag, kFourKeys, kTruth), 21, kThreeChannels);
  const auto r = fit(dir, {trace_of(csv, {}, false)}, kThreeChannels, kFourKeys, {0.09, 1.3, 11.0, 2.2});
  ASSERT_EQ(r.status, optim::FitStatus::Converged) << r.message;
  ASSERT_EQ(r.traces.size(), 1u);
  for (const auto& c : r.traces[0].channels) {
    EXPECT_TRUE(c.noise_estimated);
    EXPECT_NEAR(c.noise_sd / noise_sd(c.channel), 1.0, 0.15) << common::name_of(c.channel); // ~120 samples: +-7 % at 1 sd
  }
  for (std::size_t j = 0; j < kFourKeys.size(); ++j) EXPECT_TRUE(near_truth(r.values[j], kTruth[j])) << kFourKeys[j];
}

// The rig's clock started 7 ms before the solenoid command: the offset is fitted with the rest.
TEST(Calibration, TheRigsTimeOffsetIsFittedWithinThreeStandardErrors) {
  const fs::path dir = test::scratch_dir("calibration_offset");
  const std::vector<std::string> keys = {"cone.friction_dynamic", "actuator.solenoid_delay_ms"};
  const std::vector<double> truth = {0.1, 10.0};
  const std::string csv = synthetic_trace(with_values(kConstantDrag, keys, truth), 31, kThreeChannels, 7e-3);
  const auto r = fit(dir, {trace_of(csv, {}, true, "fit_time_offset = true\ntime_offset_ms = 3.0\n")}, kThreeChannels, keys, {0.09, 12.0});
  ASSERT_EQ(r.status, optim::FitStatus::Converged) << r.message;
  ASSERT_EQ(r.values.size(), 3u);
  EXPECT_EQ(r.values[2].key, "trace[1].time_offset_ms");
  EXPECT_EQ(r.values[2].unit, "ms");
  EXPECT_TRUE(near_truth(r.values[2], 7.0)) << r.values[2].value << " +- " << r.values[2].standard_error;
  for (std::size_t j = 0; j < keys.size(); ++j) EXPECT_TRUE(near_truth(r.values[j], truth[j])) << keys[j];
  EXPECT_NEAR(r.traces[0].time_offset_s, r.values[2].value * 1e-3, 1e-12);
}

// ---- the shipped example (README "Calibration") ----------------------------------------------

const fs::path kExampleDir = fs::path(SYNCOPT_SOURCE_DIR) / "tests" / "data" / "calibration";

// What its manifest says it is: the bundled case with the "rig's" three values, 1 kHz, a clock
// started 5 ms early, seed 2026.
std::string example_trace() {
  const cases::CaseSet rig = cases::load_case_file(kPaperCase, {"cone.friction_dynamic=0.092", "actuator.apply_orifice_diameter_mm=1.1",
                                                                 "actuator.solenoid_delay_ms=12"});
  calibration::SyntheticTraceOptions options;
  for (Channel ch : kThreeChannels) options.noise_sd[ch] = noise_sd(ch);
  options.seed = 2026;
  options.rig_offset_s = 5e-3;
  return calibration::synthetic_trace_csv(rig.gear(rig.default_gear), kThreeChannels, options);
}

TEST(Calibration, TheShippedExampleTraceIsTheSyntheticTraceItsManifestDescribes) {
  if (std::getenv("SYNCOPT_REGENERATE_EXAMPLES") != nullptr) test::write_text(kExampleDir / "example_trace.csv", example_trace());
  EXPECT_EQ(test::read_text(kExampleDir / "example_trace.csv"), example_trace());
}

TEST(Calibration, TheExampleIsOutsideItsTolerancesBeforeTheFitAndWithinAfter) {
  const calibration::Calibration cal(cases::CaseSource::from_file(kPaperCase), {}, calibration::read_manifest(kExampleDir / "manifest.toml"));
  for (const auto& t : cal.validate()) EXPECT_FALSE(t.within_tolerance());
  calibration::CalibrationOptions options;
  for (const char* k : {"cone.friction_dynamic", "actuator.apply_orifice_diameter_mm", "actuator.solenoid_delay_ms"})
    options.fit.push_back(calibration::parse_fit_key(k));
  const auto r = cal.calibrate(options);
  ASSERT_EQ(r.status, optim::FitStatus::Converged) << r.message;
  const std::vector<double> rig = {0.092, 1.1, 12.0, 5.0};
  ASSERT_EQ(r.values.size(), rig.size());
  for (std::size_t j = 0; j < rig.size(); ++j) EXPECT_TRUE(near_truth(r.values[j], rig[j])) << r.values[j].key << " = " << r.values[j].value;
  for (const auto& t : r.traces) EXPECT_TRUE(t.within_tolerance()) << t.source;
}

// The example's rig differs in three values: fitting two leaves residuals far above the noise.
TEST(Calibration, ResidualsFarAboveTheGivenNoiseAreFlaggedAsALackOfFit) {
  const calibration::Calibration cal(cases::CaseSource::from_file(kPaperCase), {}, calibration::read_manifest(kExampleDir / "manifest.toml"));
  calibration::CalibrationOptions options;
  for (const char* k : {"cone.friction_dynamic", "actuator.solenoid_delay_ms"}) options.fit.push_back(calibration::parse_fit_key(k));
  const auto two = cal.calibrate(options);
  EXPECT_GT(two.residual_variance, 2.0);
  EXPECT_TRUE(any_warning_has(two, "times the noise the manifest gives")) << warnings_of(two);
  options.fit.push_back(calibration::parse_fit_key("actuator.apply_orifice_diameter_mm"));
  const auto three = cal.calibrate(options);
  EXPECT_LT(three.residual_variance, 1.3);
  EXPECT_FALSE(any_warning_has(three, "times the noise")) << warnings_of(three);
}

TEST(Calibration, CalibrateOutWritesALoadableCaseTheJsonAndEachTracesOverlay) {
  const fs::path dir = test::scratch_dir("calibration_out");
  const std::string manifest = (kExampleDir / "manifest.toml").string();
  const auto r = test::run_cli("calibrate --json --traces '" + manifest + "' --fit cone.friction_dynamic --fit actuator.apply_orifice_diameter_mm "
                               "--fit actuator.solenoid_delay_ms --out '" + (dir / "out").string() + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  EXPECT_EQ(json.at("status"), "converged");
  ASSERT_EQ(json.at("values").size(), 4u);
  EXPECT_EQ(json.at("values")[0].at("key"), "cone.friction_dynamic");
  EXPECT_EQ(json.at("correlation").at("matrix").size(), 4u);
  EXPECT_TRUE(json.contains("provenance"));
  EXPECT_EQ(test::without_provenance(test::read_text(dir / "out" / "calibration.json")), test::without_provenance(r.out));
  // The calibrated case: loadable, the fitted value on its line with its interval.
  const std::string toml = test::read_text(dir / "out" / "calibrated.toml");
  EXPECT_NE(toml.find("friction_dynamic = "), std::string::npos);
  EXPECT_NE(toml.find("# fitted: "), std::string::npos) << toml;
  const cases::CaseSet calibrated = cases::load_case_file(dir / "out" / "calibrated.toml");
  EXPECT_DOUBLE_EQ(calibrated.gear(4).cone.friction_dynamic, json.at("values")[0].at("value").get<double>());
  // The overlay: data always, figures where gnuplot is.
  const std::string overlay = test::read_text(dir / "out" / "trace1_example_trace_overlay.csv");
  EXPECT_EQ(overlay.substr(0, overlay.find('\n')),
            "time_s,measured_sleeve_position_m,simulated_sleeve_position_m,residual_sleeve_position_m,measured_p1_pa,simulated_p1_pa,"
            "residual_p1_pa,measured_slip_rad_s,simulated_slip_rad_s,residual_slip_rad_s");
  // The report in check's format: the values table, each trace's section, provenance.
  const std::string md = test::read_text(dir / "out" / "report.md");
  for (const char* part : {"# Calibration report", "## Fitted values", "| `cone.friction_dynamic` |", "### Correlation", "## Trace 1:",
                           "| cone_contact |", "## Provenance"})
    EXPECT_NE(md.find(part), std::string::npos) << part;
  const std::string html = test::read_text(dir / "out" / "report.html");
  EXPECT_NE(html.find("Fitted values</h2>"), std::string::npos);
  if (std::system("command -v gnuplot > /dev/null 2>&1") == 0) {
    EXPECT_NE(html.find("<svg"), std::string::npos); // the overlay inline
    const std::string svg = test::read_text(dir / "out" / "trace1_example_trace_overlay.svg");
    for (const char* label : {"sleeve position [mm]", "residual [mm]", "P1 apply [bar]", "slip [rad/s]", "time on the rig clock [ms]", "measured"})
      EXPECT_NE(svg.find(label), std::string::npos) << label;
  }
}

// Ctrl-C during a fit: exit 130, the best point so far said as --set overrides, nothing written.
TEST(Calibration, CtrlCDuringAFitSaysTheBestPointSoFarAndWritesNothing) {
  const fs::path dir = test::scratch_dir("calibration_interrupt");
  std::string manifest; // the example ten times: a fit of about two seconds
  for (int i = 0; i < 10; ++i) manifest += "[[trace]]\nfile = '" + (kExampleDir / "example_trace.csv").string() + "'\ntime_offset_ms = 5.0\n";
  test::write_text(dir / "manifest.toml", manifest);
  const fs::path err = dir / "err.txt", out = dir / "out";
  test::ChildRun run{{"calibrate", "--traces", (dir / "manifest.toml").string(), "--fit", "cone.friction_dynamic", "--fit",
                      "actuator.apply_orifice_diameter_mm", "--threads", "1", "--out", out.string()}};
  run.stderr_file = err;
  const pid_t child = test::start_syncopt(run);
  // Once the first iteration is reported (the progress line), not after a guessed time: "0 of 50
  // iterations" comes before any iteration has ended, so a signal then finds no best point yet.
  auto iterated = [](const std::string& said) {
    std::istringstream lines(said);
    int done = 0, total = 0;
    for (std::string line; std::getline(lines, line);)
      if (std::sscanf(line.c_str(), "calibrate: %d of %d iterations", &done, &total) == 2 && done > 0) return true;
    return false;
  };
  for (int i = 0; i < 3000 && !iterated(test::read_text(err)); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ::kill(child, SIGINT);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130) << test::read_text(err);
  const std::string said = test::read_text(err);
  EXPECT_NE(said.find("the best point so far (iteration "), std::string::npos) << said;
  EXPECT_NE(said.find("--set cone.friction_dynamic="), std::string::npos) << said;
  EXPECT_FALSE(fs::exists(out));
}

// ---- bad input: exit 2, the file, line and column named, nothing written ------------------------

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}
std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

struct BadRun {
  test::CliResult result;
  bool out_written = false;
};

// `calibrate` (or `validate`) on a manifest of one trace with `csv`, asking for --out.
BadRun run_on(const std::string& name, const std::string& csv, const std::string& manifest_extra = "", const std::string& args = "",
              const std::string& command = "calibrate --fit cone.friction_dynamic") {
  const fs::path dir = test::scratch_dir("calibration_input_" + name);
  test::write_text(dir / "bad.csv", csv);
  test::write_text(dir / "manifest.toml", "[[trace]]\nfile = \"bad.csv\"\n" + manifest_extra);
  BadRun r;
  r.result = test::run_cli(command + " --traces '" + (dir / "manifest.toml").string() + "' --out '" + (dir / "out").string() + "' " + args, dir);
  r.out_written = fs::exists(dir / "out");
  return r;
}

const std::string& good_csv() {
  static const std::string csv = synthetic_trace(kConstantDrag, 41, kThreeChannels);
  return csv;
}

void expect_refused(const BadRun& r, const std::string& where, const std::string& what) {
  EXPECT_EQ(r.result.exit_code, 2) << r.result.err;
  EXPECT_NE(r.result.err.find(where), std::string::npos) << r.result.err;
  EXPECT_NE(r.result.err.find(what), std::string::npos) << r.result.err;
  EXPECT_FALSE(r.out_written);
}

TEST(CalibrationInput, TimeThatDoesNotIncreaseNamesItsLineAndColumn) {
  auto lines = lines_of(good_csv());
  std::swap(lines[10], lines[11]); // rows 10 and 11: line 12 holds the earlier time
  expect_refused(run_on("time", joined(lines), "set = [\"drag.model=constant\", \"operating.initial_slip_rad_s=-82.27\"]\n"), "bad.csv:12:1: time_s",
                 "time does not increase");
}

TEST(CalibrationInput, NanInAChannelNamesItsLineColumnAndChannel) {
  auto lines = lines_of(good_csv());
  lines[5] = lines[5].substr(0, lines[5].rfind(',') + 1) + "nan"; // the slip of row 5
  const std::size_t column = lines[5].rfind(',') + 2;
  expect_refused(run_on("nan", joined(lines)), "bad.csv:6:" + std::to_string(column) + ": slip_rad_s", "'nan' is not a finite number");
}

TEST(CalibrationInput, MissingTimeColumnIsNamed) {
  auto lines = lines_of(good_csv());
  lines[0].replace(0, 6, "t");
  expect_refused(run_on("no_time", joined(lines)), "bad.csv:1: time_s", "no time_s column");
}

TEST(CalibrationInput, APositionInMillimetresGetsTheUnitSlipHint) {
  auto lines = lines_of(good_csv());
  std::ostringstream mm;
  mm << lines[0] << "\n";
  for (std::size_t k = 1; k < lines.size(); ++k) { // the sleeve position times 1000
    const std::size_t a = lines[k].find(','), b = lines[k].find(',', a + 1);
    mm << lines[k].substr(0, a + 1) << common::shortest_number(std::stod(lines[k].substr(a + 1, b - a - 1)) * 1000) << lines[k].substr(b) << "\n";
  }
  const BadRun r = run_on("mm", mm.str());
  expect_refused(r, "bad.csv:", "millimetres where metres are expected");
  EXPECT_NE(r.result.err.find("sleeve_position_m"), std::string::npos);
}

TEST(CalibrationInput, ApplyPressureInBarGetsTheUnitSlipHint) {
  auto lines = lines_of(good_csv());
  std::ostringstream bar;
  bar << lines[0] << "\n";
  for (std::size_t k = 1; k < lines.size(); ++k) { // p1 divided by 1e5
    const std::size_t a = lines[k].find(','), b = lines[k].find(',', a + 1), c = lines[k].find(',', b + 1);
    bar << lines[k].substr(0, b + 1) << common::shortest_number(std::stod(lines[k].substr(b + 1, c - b - 1)) / 1e5) << lines[k].substr(c) << "\n";
  }
  expect_refused(run_on("bar", bar.str()), "bad.csv:2: p1_pa", "bar or MPa where pascals are expected");
}

TEST(CalibrationInput, FewerThanTwentySamplesAreRefused) {
  auto lines = lines_of(good_csv());
  lines.resize(15);
  expect_refused(run_on("short", joined(lines)), "bad.csv:15: time_s", "at least 20 are needed");
}

TEST(CalibrationInput, ATraceFarLongerThanTMaxIsRefused) {
  std::ostringstream csv;
  csv << "time_s,sleeve_position_m\n";
  for (int k = 0; k < 30; ++k) csv << k * 0.1 << ",0.001\n"; // 2.9 s against t_max = 1 s
  expect_refused(run_on("long", csv.str()), "bad.csv:31: time_s", "more than 2 x the case's t_max");
}

// What a spreadsheet or a rig's logger writes: a byte-order mark is read past; semicolons and
// time in milliseconds get a hint naming the slip.
TEST(CalibrationInput, SpreadsheetExportsAreReadOrGetAHint) {
  const BadRun bom = run_on("bom", "\xEF\xBB\xBF" + good_csv(), "set = [\"drag.model=constant\", \"operating.initial_slip_rad_s=-82.27\"]\n", "",
                            "validate");
  EXPECT_EQ(bom.result.exit_code, 0) << bom.result.err;
  std::string semicolons = good_csv();
  std::replace(semicolons.begin(), semicolons.end(), ',', ';');
  expect_refused(run_on("semicolons", semicolons), "bad.csv:1: time_s", "the fields are separated by ';'");
  std::ostringstream in_ms;
  in_ms << "time_s,sleeve_position_m\n";
  for (int k = 0; k < 150; ++k) in_ms << k << ",0.001\n"; // 0..149 "s": milliseconds
  expect_refused(run_on("milliseconds", in_ms.str()), "bad.csv:151: time_s", "is time_s in milliseconds where seconds are expected?");
}

TEST(CalibrationInput, AnUnknownManifestKeyOrChannelIsNamedWithItsLine) {
  expect_refused(run_on("manifest_key", good_csv(), "weight = { slip_rad_s = 2.0 }\n"), "manifest.toml:3:", "trace[1].weight: unknown key");
  expect_refused(run_on("manifest_channel", good_csv(), "noise = { slip_rpm = 2.0 }\n"), "manifest.toml:3:", "trace[1].noise.slip_rpm: not a channel");
  expect_refused(run_on("manifest_nan", good_csv(), "noise = { slip_rad_s = nan }\n"), "manifest.toml:3:", "outside the accepted range");
}

// Issue 36 item 11: a trace's own set of the fitted key was found by a prefix match, so a
// per-gear form ("gears.4.cone.friction_dynamic") passed and silently beat the fitted value; a
// noise of 1e-300 overflowed the cost ("converged after 0 iterations").
TEST(CalibrationInput, ATracesPerGearSetOfTheFittedKeyAndANoiseBelowAnyTransducersAreRefused) {
  const std::string drag = "set = [\"drag.model=constant\", \"operating.initial_slip_rad_s=-82.27\", \"gears.4.cone.friction_dynamic=0.1\"]\n";
  expect_refused(run_on("fit_per_gear_set", good_csv(), drag), "--fit cone.friction_dynamic", "sets it for one trace ('gears.4.cone.friction_dynamic=0.1')");
  const std::string tiny = "set = [\"drag.model=constant\", \"operating.initial_slip_rad_s=-82.27\"]\nnoise = { slip_rad_s = 1e-300 }\n";
  expect_refused(run_on("noise_tiny", good_csv(), tiny), "trace[1].noise.slip_rad_s", "1e-300 is outside the accepted range (1e-12, 1e+09]");
}

// Issue 36 item 11: a key the case gives per gear, fitted to traces of gears that differ in it
// (dct6's cone.mean_diameter_mm: 100 mm in gear 1, 95 mm in gear 4), would replace both with one
// value without a word: refused, naming each gear's value.
TEST(CalibrationInput, AKeyTheCaseGivesPerGearIsNotFittedAcrossGearsThatDiffer) {
  const fs::path dir = test::scratch_dir("calibration_input_per_gear");
  test::write_text(dir / "a.csv", good_csv());
  test::write_text(dir / "manifest.toml", "[[trace]]\nfile = \"a.csv\"\ngear = 1\n[[trace]]\nfile = \"a.csv\"\ngear = 4\n");
  const std::string dct6 = std::string(SYNCOPT_CASES_DIR) + "/dct6.toml";
  const auto r = test::run_cli("--case '" + dct6 + "' calibrate --fit cone.mean_diameter_mm --traces '" + (dir / "manifest.toml").string() +
                                   "' --out '" + (dir / "out").string() + "'",
                               dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--fit cone.mean_diameter_mm: the case gives it per gear (gear 1: 100 mm, gear 4: 95 mm)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(CalibrationInput, AManifestOfMoreThan64TracesIsRefused) {
  std::string many;
  for (int i = 0; i < 65; ++i) many += "[[trace]]\nfile = 'bad.csv'\n";
  const fs::path dir = test::scratch_dir("calibration_input_many");
  test::write_text(dir / "bad.csv", good_csv());
  test::write_text(dir / "manifest.toml", many);
  const auto r = test::run_cli("validate --traces '" + (dir / "manifest.toml").string() + "'", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("the manifest lists 65 traces; accepted at most 64"), std::string::npos) << r.err;
}

TEST(CalibrationInput, AMissingTraceFileIsNamed) {
  const fs::path dir = test::scratch_dir("calibration_input_missing");
  test::write_text(dir / "manifest.toml", "[[trace]]\nfile = \"absent.csv\"\n");
  const auto r = test::run_cli("validate --traces '" + (dir / "manifest.toml").string() + "'", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("absent.csv"), std::string::npos) << r.err;
}

TEST(CalibrationInput, BadFitKeysAndOptionsExitTwo) {
  const std::string drag = "set = [\"drag.model=constant\", \"operating.initial_slip_rad_s=-82.27\"]\n";
  expect_refused(run_on("fit_unknown", good_csv(), drag, "", "calibrate --fit cone.friction"), "--fit: 'cone.friction'", "not a case key");
  expect_refused(run_on("fit_nan", good_csv(), drag, "", "calibrate --fit cone.friction_dynamic=nan:0.2"), "--fit cone.friction_dynamic=nan:0.2",
                 "not a finite number");
  expect_refused(run_on("fit_order", good_csv(), drag, "", "calibrate --fit cone.friction_dynamic=0.2:0.1"), "--fit", "LOW must be below HIGH");
  // Issue 36 item 15: the range, not the order, named where the range is the problem; a near miss suggested.
  expect_refused(run_on("fit_range", good_csv(), drag, "", "calibrate --fit cone.friction_dynamic=-1:0.2"), "--fit", "-1 is outside cone.friction_dynamic's accepted range");
  expect_refused(run_on("fit_near_miss", good_csv(), drag, "", "calibrate --fit cone.friction_dynamc"), "--fit", "did you mean 'cone.friction_dynamic'");
  expect_refused(run_on("fit_text", good_csv(), drag, "", "calibrate --fit drag.model"), "--fit: 'drag.model'", "not a number key");
  expect_refused(run_on("fit_shared", good_csv(), "set = [\"drag.model=constant\", \"operating.initial_slip_rad_s=-82.27\", \"drag.constant_nm=2\"]\n",
                        "", "calibrate --fit drag.constant_nm"),
                 "--fit drag.constant_nm", "a fitted value is shared by all");
  expect_refused(run_on("loss_nan", good_csv(), drag, "--loss-scale nan"), "--loss-scale", "");
  expect_refused(run_on("trace_set", good_csv(), "set = [\"cone.angle_deg=60\"]\n"), "manifest.toml:1:1: trace[1].set", "cone.angle_deg");
}

// Every number option of calibrate: NaN, inf, empty, out of range and partial numbers exit 2 naming it.
TEST(CalibrationInput, EveryNumberOptionRejectsNanInfEmptyAndOutOfRange) {
  const std::string drag = "set = [\"drag.model=constant\", \"operating.initial_slip_rad_s=-82.27\"]\n";
  int k = 0;
  for (const char* option : {"--loss-scale", "--max-iterations", "--max-simulations"})
    for (const char* value : {"nan", "inf", "-inf", "''", "0", "1e9", "3x"}) {
      const BadRun r = run_on("option_" + std::to_string(k++), good_csv(), drag, std::string(option) + " " + value);
      EXPECT_EQ(r.result.exit_code, 2) << option << " " << value << ": " << r.result.err;
      EXPECT_NE(r.result.err.find(option), std::string::npos) << option << " " << value << ": " << r.result.err;
      EXPECT_FALSE(r.out_written);
    }
  for (const char* value : {"''", "huber2", "NaN"}) {
    const BadRun r = run_on("loss_" + std::to_string(k++), good_csv(), drag, std::string("--loss ") + value);
    EXPECT_EQ(r.result.exit_code, 2) << value << ": " << r.result.err;
    EXPECT_NE(r.result.err.find("--loss"), std::string::npos) << r.result.err;
  }
  expect_refused(run_on("fit_empty", good_csv(), drag, "", "calibrate --fit ''"), "--fit", "not a case key");
  expect_refused(run_on("fit_inf", good_csv(), drag, "", "calibrate --fit cone.friction_dynamic=0.05:inf"), "--fit", "not a finite number");
  expect_refused(run_on("traces_empty", good_csv(), drag, "--traces ''", "validate"), "--traces", "");
  expect_refused(run_on("offset_inf", good_csv(), drag + "time_offset_ms = inf\n"), "manifest.toml:4:", "trace[1].time_offset_ms");
  expect_refused(run_on("end_empty", good_csv(), drag + "end_ms = \"\"\n"), "manifest.toml:4:", "trace[1].end_ms: expected a number");
}

TEST(CalibrationInput, ColumnsThatAreNoChannelAreIgnoredWithANote) {
  auto lines = lines_of(good_csv());
  lines[0] += ",oil_temp_c";
  for (std::size_t k = 1; k < lines.size(); ++k) lines[k] += ",40";
  const BadRun r = run_on("ignored", joined(lines), "set = [\"drag.model=constant\", \"operating.initial_slip_rad_s=-82.27\"]\n", "", "validate");
  EXPECT_EQ(r.result.exit_code, 0) << r.result.err;
  EXPECT_NE(r.result.err.find("column 'oil_temp_c' is no channel of the model; ignored"), std::string::npos) << r.result.err;
}

} // namespace
} // namespace syncopt
