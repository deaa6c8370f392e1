// Drag model speed: one evaluation of the full model, one table lookup, and the whole default
// drag map (every gear x both directions x 50 engine speeds x 4 oil temperatures).

#include <benchmark/benchmark.h>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/model/drag_map.hpp"
#include "syncopt/model/drag_torque.hpp"
#include "syncopt/model/oil.hpp"

namespace {

using namespace syncopt;

cases::CaseSet dct6() { return cases::load_case_file(std::filesystem::path(SYNCOPT_CASES_DIR) / "dct6.toml"); }

void BM_DragEvaluation(benchmark::State& state) {
  const model::Case c = dct6().gear(4);
  const model::ShiftKinematics k = model::shift_kinematics(c.transmission, 4, 5, 3000 * 2 * model::kPi / 60);
  double w = 0.95 * k.engine_rad_s;
  for (auto _ : state) {
    benchmark::DoNotOptimize(model::gear_drag(c.transmission, c.oil, c.drag.components, k, w, c.oil.temperature_k));
    w += 1e-6;
  }
}
BENCHMARK(BM_DragEvaluation);

void BM_DragTableLookup(benchmark::State& state) {
  const model::Case c = dct6().gear(4);
  const auto drag = model::make_shift_drag(c);
  double slip = -40;
  for (auto _ : state) {
    benchmark::DoNotOptimize(drag->torque_nm(slip));
    slip = slip > 10 ? -80 : slip + 0.37;
  }
}
BENCHMARK(BM_DragTableLookup);

void BM_DefaultDragMap(benchmark::State& state) {
  const cases::CaseSet set = dct6();
  std::vector<double> temps;
  for (double t_c : {40.0, 0.0, -20.0, -30.0}) temps.push_back(t_c + model::kCelsiusToKelvin);
  long points = 0;
  for (auto _ : state) {
    for (const model::Case& c : set.gears) points += static_cast<long>(model::drag_map(c, temps, 50).size());
  }
  state.counters["points"] = static_cast<double>(points) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_DefaultDragMap)->Unit(benchmark::kMillisecond);

} // namespace
