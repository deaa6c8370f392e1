// Engagement speed: one default engagement, and a batch of 1000 over varied designs.
// Report medians (--benchmark_repetitions) and steps / RHS evaluations per engagement.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/model/drag_torque.hpp"
#include "syncopt/model/engagement.hpp"

namespace {

using namespace syncopt;

model::Case default_case() {
  return cases::load_case_file(std::filesystem::path(SYNCOPT_CASES_DIR) / "paper_4th_gear.toml").gears.front();
}

// The largest relative difference of any phase end or the total from a reference run: the
// accuracy that a speed-up must keep (issue 10: within 1e-4 of rtol 1e-10).
double largest_relative_error(const model::EngagementResult& r, const model::EngagementResult& ref) {
  if (r.outcome != ref.outcome || r.phases.size() != ref.phases.size()) return 1.0;
  double worst = 0;
  for (std::size_t i = 0; i < r.phases.size(); ++i)
    if (ref.phases[i].end_s > 0)
      worst = std::max(worst, std::abs(r.phases[i].end_s - ref.phases[i].end_s) / ref.phases[i].end_s);
  return worst;
}

model::EngagementResult reference_run(model::Case c, const model::ShiftDrag& drag) {
  c.solver.method = model::IntegrationMethod::Bdf;
  c.solver.relative_tolerance = 1e-10;
  c.solver.max_steps = 2000000;
  return model::EngagementSimulator(c, drag).simulate();
}

void counters(benchmark::State& state, long steps, long rhs, long engagements) {
  state.counters["steps_per_engagement"] = static_cast<double>(steps) / engagements;
  state.counters["rhs_per_engagement"] = static_cast<double>(rhs) / engagements;
  state.counters["engagements"] = benchmark::Counter(static_cast<double>(engagements), benchmark::Counter::kIsRate);
}

void BM_DefaultEngagement(benchmark::State& state) {
  const model::Case c = default_case();
  const auto drag = model::make_shift_drag(c);
  model::EngagementSimulator sim(c, *drag);
  const model::EngagementResult reference = reference_run(c, *drag);
  long steps = 0, rhs = 0, n = 0;
  double error = 0;
  for (auto _ : state) {
    const model::EngagementResult r = sim.simulate();
    benchmark::DoNotOptimize(r.total_time_s);
    error = std::max(error, largest_relative_error(r, reference));
    steps += r.solver.steps;
    rhs += r.solver.rhs_evaluations;
    ++n;
  }
  counters(state, steps, rhs, n);
  state.counters["max_rel_error"] = error;
}
BENCHMARK(BM_DefaultEngagement)->Unit(benchmark::kMillisecond);

// The method comparison of docs/decisions.md: the default engagement with method m (the first
// argument, IntegrationMethod's order) at rtol 10^-k (the second), with the Jacobians and
// error-test failures beside the steps. The reference is BDF at rtol 1e-10, as everywhere.
void BM_MethodAtTolerance(benchmark::State& state) {
  model::Case c = default_case();
  c.solver.method = static_cast<model::IntegrationMethod>(state.range(0));
  c.solver.relative_tolerance = std::pow(10.0, -static_cast<double>(state.range(1)));
  state.SetLabel(std::string(model::name_of(c.solver.method)));
  const auto drag = model::make_shift_drag(c);
  model::EngagementSimulator sim(c, *drag);
  const model::EngagementResult reference = reference_run(c, *drag);
  model::IntegratorStats work;
  long n = 0;
  double error = 0;
  for (auto _ : state) {
    const model::EngagementResult r = sim.simulate();
    benchmark::DoNotOptimize(r.total_time_s);
    error = std::max(error, largest_relative_error(r, reference));
    work += r.solver;
    ++n;
  }
  counters(state, work.steps, work.rhs_evaluations, n);
  state.counters["jacobians_per_engagement"] = static_cast<double>(work.jacobian_evaluations) / n;
  state.counters["error_test_failures"] = static_cast<double>(work.error_test_failures) / n;
  state.counters["max_rel_error"] = error;
}
BENCHMARK(BM_MethodAtTolerance)->ArgsProduct({benchmark::CreateDenseRange(0, 6, 1), {3, 4, 5, 6}})->Unit(benchmark::kMillisecond);

// 1000 designs drawn once (fixed seed) over the optimiser's box: cone angle 6-10 deg, cone
// diameter 80-110 mm, chamfer angle 55-75 deg, chamfer pitch diameter 1.1-1.3 x cone.
void BM_BatchOf1000Designs(benchmark::State& state) {
  const model::Case base = default_case();
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<model::Case> designs(1000, base);
  for (model::Case& c : designs) {
    c.cone.angle_rad = (6 + 4 * u(rng)) * model::kPi / 180;
    c.cone.mean_radius_m = (0.080 + 0.030 * u(rng)) / 2;
    c.chamfer.angle_rad = (55 + 20 * u(rng)) * model::kPi / 180;
    c.chamfer.pitch_radius_m = c.cone.mean_radius_m * (1.1 + 0.2 * u(rng));
  }
  const auto drag = model::make_shift_drag(base);
  std::vector<model::EngagementResult> references;
  for (const model::Case& c : designs) references.push_back(reference_run(c, *drag));
  long steps = 0, rhs = 0, n = 0;
  double error = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < designs.size(); ++i) {
      model::EngagementSimulator sim(designs[i], *drag);
      const model::EngagementResult r = sim.simulate();
      benchmark::DoNotOptimize(r.total_time_s);
      error = std::max(error, largest_relative_error(r, references[i]));
      steps += r.solver.steps;
      rhs += r.solver.rhs_evaluations;
      ++n;
    }
  }
  counters(state, steps, rhs, n);
  state.counters["max_rel_error"] = error;
}
BENCHMARK(BM_BatchOf1000Designs)->Unit(benchmark::kMillisecond)->Iterations(1);

} // namespace
