// Samples per second of `syncopt study` on threads: 4th gear of dct6 with its friction, cone
// angle, oil temperature and engine speed scattered and the alignment random (every sample a
// new shift, so every sample also builds its drag table), rows streamed to a scratch file.
// The ranks' figure comes from scripts/study-scaling (mpirun); README "Studies at scale".

#include <benchmark/benchmark.h>

#include <filesystem>
#include <unistd.h>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/study/runner.hpp"

namespace {

using namespace syncopt;

study::StudyPlan fleet_plan(std::uint64_t samples) {
  study::StudyPlan p;
  p.gear = 4;
  p.samples = samples;
  for (const char* v : {"cone.friction_dynamic=normal:0.004", "cone.angle_deg=normal:0.15", "oil.temperature_c=uniform:0:100",
                        "operating.engine_speed_rpm=uniform:1500:5000"})
    p.keys.push_back(study::parse_uncertain_key(v));
  return p;
}

void study_samples(benchmark::State& state, const std::vector<std::string>& vary_only) {
  const cases::CaseSet set = cases::load_case_file(std::filesystem::path(SYNCOPT_CASES_DIR) / "dct6.toml");
  study::StudyPlan plan = fleet_plan(400);
  if (!vary_only.empty()) {
    plan.keys.clear();
    for (const std::string& v : vary_only) plan.keys.push_back(study::parse_uncertain_key(v));
  }
  const study::Sampler sampler(plan, set.gear(4));
  const auto csv = std::filesystem::temp_directory_path() / ("syncopt_study_bench_" + std::to_string(::getpid()) + ".csv");
  study::StudyOptions options;
  options.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    std::filesystem::remove(csv);
    benchmark::DoNotOptimize(study::run_study(sampler, csv, options));
  }
  std::filesystem::remove(csv);
  state.counters["samples_per_s"] = benchmark::Counter(static_cast<double>(sampler.samples()), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_StudyFleetSamples(benchmark::State& s) { study_samples(s, {}); }
// The same with the drag's inputs fixed (friction and geometry only): one drag table per thread.
void BM_StudyFrictionOnlySamples(benchmark::State& s) {
  study_samples(s, {"cone.friction_dynamic=normal:0.004", "cone.angle_deg=normal:0.15"});
}
BENCHMARK(BM_StudyFleetSamples)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_StudyFrictionOnlySamples)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace
