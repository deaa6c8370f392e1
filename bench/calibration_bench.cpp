// Calibration solvers measured on one problem (docs/decisions.md, Calibration): four case values
// fitted to a synthetic trace (1 kHz, three channels, seeded noise) from a start 25-30 % off, by
// Ceres' Levenberg-Marquardt and by NLopt and Ipopt minimising the same sum of squares. Counters:
// simulations, the final cost, and the worst distance from the truth in standard errors.

#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "syncopt/calibration/calibration.hpp"
#include "syncopt/calibration/synthetic_trace.hpp"
#include "syncopt/optim/solve.hpp"

namespace {

using namespace syncopt;
using calibration::Channel;

const std::vector<std::string> kKeys = {"cone.friction_dynamic", "actuator.apply_orifice_diameter_mm", "actuator.solenoid_delay_ms",
                                        "drag.constant_nm"};
const std::vector<double> kTruth = {0.10, 1.2, 10.0, 2.0};
const std::vector<double> kStart = {0.075, 1.5, 13.0, 2.6};

std::vector<std::string> sets_with(const std::vector<double>& values) {
  std::vector<std::string> sets = {"drag.model=constant", "operating.initial_slip_rad_s=-82.27"};
  for (std::size_t j = 0; j < kKeys.size(); ++j) sets.push_back(kKeys[j] + "=" + std::to_string(values[j]));
  return sets;
}

const calibration::Calibration& problem_setup() {
  static const calibration::Calibration cal = [] {
    const std::filesystem::path paper = std::filesystem::path(SYNCOPT_CASES_DIR) / "paper_4th_gear.toml";
    const auto dir = std::filesystem::temp_directory_path() / ("syncopt_bench_calibration_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const cases::CaseSet truth = cases::load_case_file(paper, sets_with(kTruth));
    calibration::SyntheticTraceOptions noise;
    noise.noise_sd = {{Channel::SleevePosition, 2e-5}, {Channel::P1, 5e3}, {Channel::Slip, 0.5}};
    std::ofstream(dir / "trace.csv") << calibration::synthetic_trace_csv(truth.gear(truth.default_gear),
                                                                         {Channel::SleevePosition, Channel::P1, Channel::Slip}, noise);
    std::ofstream(dir / "manifest.toml") << "[[trace]]\nfile = \"trace.csv\"\nnoise = { sleeve_position_m = 2e-5, p1_pa = 5e3, slip_rad_s = 0.5 }\n";
    return calibration::Calibration(cases::CaseSource::from_file(paper), sets_with(kStart), calibration::read_manifest(dir / "manifest.toml"));
  }();
  return cal;
}

std::vector<calibration::FitKey> fit_keys() {
  std::vector<calibration::FitKey> keys;
  for (const auto& k : kKeys) keys.push_back(calibration::parse_fit_key(k));
  return keys;
}

// The standard errors of Ceres' answer: the yardstick for every solver's distance from the truth.
const std::vector<double>& standard_errors() {
  static const std::vector<double> se = [] {
    calibration::CalibrationOptions options;
    options.fit = fit_keys();
    std::vector<double> out;
    for (const auto& v : problem_setup().calibrate(options).values) out.push_back(v.standard_error);
    return out;
  }();
  return se;
}

double worst_error_in_se(const std::vector<double>& x) {
  double worst = 0;
  for (std::size_t j = 0; j < x.size(); ++j) worst = std::max(worst, std::abs(x[j] - kTruth[j]) / standard_errors()[j]);
  return worst;
}

void BM_Calibrate_Ceres(benchmark::State& state) {
  calibration::CalibrationOptions options;
  options.fit = fit_keys();
  calibration::CalibrationResult r;
  for (auto _ : state) r = problem_setup().calibrate(options);
  std::vector<double> x;
  for (const auto& v : r.values) x.push_back(v.value);
  state.counters["simulations"] = r.evaluations;
  state.counters["cost"] = r.cost;
  state.counters["worst_error_se"] = worst_error_in_se(x);
}
BENCHMARK(BM_Calibrate_Ceres)->Unit(benchmark::kMillisecond);

// The same residuals as one objective, 1/2 sum r^2, for the general-purpose back ends.
class SumOfSquares final : public optim::Problem {
 public:
  explicit SumOfSquares(optim::LeastSquaresProblem& p) : p_(p) {}
  std::vector<optim::Variable> variables() const override { return p_.variables(); }
  std::vector<std::string> constraint_names() const override { return {}; }
  optim::PointValues evaluate(const std::vector<double>& x) override {
    std::vector<double> r(static_cast<std::size_t>(p_.residual_count()));
    optim::PointValues v;
    v.ok = p_.residuals(x, r, v.error);
    for (double e : r) v.objective += 0.5 * e * e;
    return v;
  }
  bool concurrent_evaluation() const override { return true; }

 private:
  optim::LeastSquaresProblem& p_;
};

void general_solver(benchmark::State& state, optim::Backend backend, const char* algorithm) {
  optim::SolveResult r;
  for (auto _ : state) {
    const auto lsq = problem_setup().least_squares_problem(fit_keys());
    SumOfSquares problem(*lsq);
    optim::SolverOptions options;
    options.backend = backend;
    options.algorithm = algorithm;
    options.max_evaluations = 2000;
    options.relative_tolerance = 1e-8;
    r = optim::solve(problem, options);
  }
  state.counters["simulations"] = r.evaluations;
  state.counters["cost"] = r.values.objective;
  state.counters["worst_error_se"] = worst_error_in_se(r.x);
}
void BM_Calibrate_NloptCobyla(benchmark::State& s) { general_solver(s, optim::Backend::NLopt, "cobyla"); }
void BM_Calibrate_NloptSlsqp(benchmark::State& s) { general_solver(s, optim::Backend::NLopt, "slsqp"); }
void BM_Calibrate_Ipopt(benchmark::State& s) { general_solver(s, optim::Backend::Ipopt, ""); }
BENCHMARK(BM_Calibrate_NloptCobyla)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Calibrate_NloptSlsqp)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Calibrate_Ipopt)->Unit(benchmark::kMillisecond)->Iterations(1);

} // namespace
