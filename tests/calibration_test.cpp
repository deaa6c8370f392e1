// Calibration to measured traces (calibration/, `syncopt calibrate`, `syncopt validate`):
// synthetic truth simulated with known values and seeded noise, fitted from a start 25-30 % off;
// the intervals' coverage over 40 seeds; identifiability flags; every bad trace refused.

#include <cmath>
#include <filesystem>
#include <iostream>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "calibration/calibration.hpp"
#include "common/text.hpp"
#include "model/drag_torque.hpp"
#include "tests/support/run_cli.hpp"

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

// The engagement of the case with `sets`, sampled at 1 kHz to 5 ms past its end, with seeded
// Gaussian noise of noise_sd() on each channel; `rig_offset_s` added to the time column.
std::string synthetic_trace(const std::vector<std::string>& sets, unsigned seed, const std::vector<Channel>& channels,
                            double rig_offset_s = 0, double rate_hz = 1000) {
  const cases::CaseSet set = cases::load_case_file(kPaperCase, sets);
  const model::Case& c = set.gear(set.default_gear);
  const auto drag = model::make_shift_drag(c);
  model::EngagementSimulator probe(c, *drag);
  const double end_s = probe.simulate().end_time_s;
  model::SimulationOptions options;
  options.record_trace = true;
  for (int k = 0; k / rate_hz <= end_s + 5e-3; ++k) options.sample_times_s.push_back(k / rate_hz);
  model::EngagementSimulator sim(c, *drag, options);
  const model::EngagementResult r = sim.simulate();
  std::mt19937 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  std::ostringstream os;
  os << "time_s";
  for (Channel ch : channels) os << "," << common::name_of(ch);
  os << "\n";
  for (const model::TraceSample& s : r.trace) {
    os << common::shortest_number(s.t_s + rig_offset_s);
    for (Channel ch : channels) os << "," << common::shortest_number(calibration::spec_of(ch).simulated(s) + noise_sd(ch) * unit(rng));
    os << "\n";
  }
  return os.str();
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

bool any_warning_has(const calibration::CalibrationResult& r, const std::string& text) {
  for (const auto& w : r.warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

TEST(Calibration, RecoversFourValuesFromAStartUpTo30PercentOffWithinTheirIntervals) {
  const fs::path dir = test::scratch_dir("calibration_recovery");
  const std::string csv = synthetic_trace(with_values(kConstantDrag, kFourKeys, kTruth), 1, kThreeChannels);
  const std::vector<double> start = {0.075, 1.5, 13.0, 2.6}; // -25 %, +25 %, +30 %, +30 %
  const auto r = fit(dir, {trace_of(csv)}, kThreeChannels, kFourKeys, start);
  ASSERT_EQ(r.status, optim::FitStatus::Converged) << r.message;
  ASSERT_EQ(r.values.size(), 4u);
  for (std::size_t j = 0; j < 4; ++j) {
    const auto& v = r.values[j];
    EXPECT_TRUE(covers(v, kTruth[j])) << v.key << " = " << v.value << " +- " << v.standard_error << ", truth " << kTruth[j];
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
    EXPECT_TRUE(covers(both.values[j], kTruth[j])) << kFourKeys[j];
  }
  ASSERT_EQ(both.traces.size(), 2u);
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
TEST(Calibration, FrictionAndDragFromOneShiftAreFlaggedYetTheirIntervalsCoverTheTruth) {
  const fs::path dir = test::scratch_dir("calibration_friction_drag");
  const std::vector<std::string> keys = {"cone.friction_dynamic", "drag.constant_nm"};
  const std::vector<double> truth = {0.1, 2.0};
  const TraceSpec nominal = trace_of(synthetic_trace(with_values(kConstantDrag, keys, truth), 11, kThreeChannels));
  const auto one = fit(dir, {nominal}, kThreeChannels, keys, {0.09, 2.4});
  EXPECT_TRUE(any_warning_has(one, "cone.friction_dynamic and drag.constant_nm cannot be told apart")) << warnings_of(one);
  EXPECT_GT(one.correlation(0, 1), 0.95);
  for (std::size_t j = 0; j < keys.size(); ++j) EXPECT_TRUE(covers(one.values[j], truth[j])) << keys[j];
}

// Friction and drag act only once the cone touches: a trace cut before cone contact cannot see them.
TEST(Calibration, AValueNothingMeasuredRespondsToIsFlagged) {
  const fs::path dir = test::scratch_dir("calibration_unseen");
  const std::string csv = synthetic_trace(kConstantDrag, 5, kThreeChannels, 0, 2000);
  const auto r = fit(dir, {trace_of(csv, {}, true, "end_ms = 15.0\n")}, kThreeChannels, {"cone.friction_dynamic", "actuator.apply_orifice_diameter_mm"},
                     {0.1, 1.2});
  EXPECT_TRUE(any_warning_has(r, "nothing in these traces responds to cone.friction_dynamic")) << warnings_of(r);
  EXPECT_FALSE(any_warning_has(r, "responds to actuator.apply_orifice_diameter_mm")) << warnings_of(r);
}

} // namespace
} // namespace syncopt
