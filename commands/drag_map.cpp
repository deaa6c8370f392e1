#include "syncopt/commands/drag_map.hpp"

#include <mutex>

#include "syncopt/cases/number_text.hpp"
#include "syncopt/commands/gears.hpp"
#include "syncopt/commands/option_rules.hpp"
#include "syncopt/model/oil.hpp"
#include "syncopt/parallel/work_pool.hpp"

namespace syncopt::commands {

std::optional<OptionsError> DragMapOptions::problem() const {
  if (speeds < cases::kMinMapSpeeds || speeds > cases::kMaxMapSpeeds)
    return OptionsError("speeds", std::to_string(speeds) + " is outside [" + std::to_string(cases::kMinMapSpeeds) + ", " +
                                      std::to_string(cases::kMaxMapSpeeds) + "]");
  return oil_temperatures_problem("oil_temps_c", oil_temps_c);
}

bool DragMapOptions::IsValid(std::string* why) const { return is_valid(problem(), why); }

DragMapResult drag_map(const cases::CaseSet& set, const DragMapOptions& options, const RunControl& run) {
  if (const std::optional<OptionsError> p = options.problem()) throw *p;
  const std::vector<const model::Case*> gears = gears_of(set, options.gear);
  DragMapResult out;
  out.source = set.source;
  out.temperatures_c = options.oil_temps_c;
  if (out.temperatures_c.empty()) out.temperatures_c.push_back(gears.front()->oil.temperature_k - model::kCelsiusToKelvin);
  std::vector<double> temps_k;
  for (double t : out.temperatures_c) temps_k.push_back(t + model::kCelsiusToKelvin);
  std::vector<std::vector<model::DragMapPoint>> maps(gears.size());
  std::mutex lock;
  std::size_t done = 0;
  if (run.progress) run.progress(0, gears.size(), "");
  parallel::run_parallel(gears.size(), run.threads, [&](std::size_t i) {
    if (run.cancel) run.cancel->throw_if_cancelled();
    maps[i] = model::drag_map(*gears[i], temps_k, options.speeds);
    if (run.progress) {
      std::lock_guard<std::mutex> hold(lock);
      run.progress(++done, gears.size(), "gear " + std::to_string(gears[i]->gear.number) + " done");
    }
  });
  for (std::size_t i = 0; i < gears.size(); ++i) {
    out.points.insert(out.points.end(), maps[i].begin(), maps[i].end());
    out.gears.push_back(gears[i]->gear.number);
  }
  return out;
}

} // namespace syncopt::commands
