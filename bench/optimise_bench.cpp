// Optimisation speed: one gear (the default 4th) and all six gears of dct6, per back end, and
// the robust objectives of 4th gear.

#include <benchmark/benchmark.h>

#include "syncopt/design/pareto.hpp"
#include "syncopt/design/synchroniser_problem.hpp"
#include "syncopt/cases/case_loader.hpp"
#include "syncopt/optim/solve.hpp"

namespace {

using namespace syncopt;

void optimise(benchmark::State& state, optim::Backend backend, bool all_gears,
              design::Objective objective = design::Objective::Design) {
  const cases::CaseSet set = cases::load_case_file(std::filesystem::path(SYNCOPT_CASES_DIR) / "dct6.toml");
  long evaluations = 0;
  for (auto _ : state) {
    for (const model::Case& c : set.gears) {
      if (!all_gears && c.gear.number != 4) continue;
      design::SynchroniserProblem p(c, c.cone.count, objective);
      optim::SolverOptions o;
      o.backend = backend;
      const optim::SolveResult r = optim::solve(p, o);
      benchmark::DoNotOptimize(r.values.objective);
      evaluations += r.evaluations;
    }
  }
  state.counters["evaluations"] = static_cast<double>(evaluations) / static_cast<double>(state.iterations());
}

void BM_OptimiseGear4_Nlopt(benchmark::State& s) { optimise(s, optim::Backend::NLopt, false); }
void BM_OptimiseGear4_Ipopt(benchmark::State& s) { optimise(s, optim::Backend::Ipopt, false); }
void BM_OptimiseSixGears_Nlopt(benchmark::State& s) { optimise(s, optim::Backend::NLopt, true); }
void BM_OptimiseSixGears_Ipopt(benchmark::State& s) { optimise(s, optim::Backend::Ipopt, true); }
// Robust design of 4th gear over dct6's envelope (36 points, 2 alignments each).
void BM_RobustMeanGear4_Nlopt(benchmark::State& s) { optimise(s, optim::Backend::NLopt, false, design::Objective::Mean); }
void BM_RobustWorstGear4_Nlopt(benchmark::State& s) { optimise(s, optim::Backend::NLopt, false, design::Objective::Worst); }
// A 10-point front of 4th gear's engagement time against its mean cone diameter.
void BM_ParetoFront10Gear4_Nlopt(benchmark::State& state) {
  const cases::CaseSet set = cases::load_case_file(std::filesystem::path(SYNCOPT_CASES_DIR) / "dct6.toml");
  const model::Case& c = set.gear(4);
  for (auto _ : state) {
    design::SynchroniserProblem p(c, c.cone.count, design::Objective::Design);
    const design::Front f = design::pareto_front(p, design::Measure::ConeDiameter, 10, {optim::Backend::NLopt}, optim::SolverOptions{});
    benchmark::DoNotOptimize(f.points.size());
    state.counters["points"] = static_cast<double>(f.points.size());
  }
}
BENCHMARK(BM_ParetoFront10Gear4_Nlopt)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_RobustMeanGear4_Nlopt)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_RobustWorstGear4_Nlopt)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_OptimiseGear4_Nlopt)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_OptimiseGear4_Ipopt)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_OptimiseSixGears_Nlopt)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_OptimiseSixGears_Ipopt)->Unit(benchmark::kSecond)->Iterations(1);

} // namespace
