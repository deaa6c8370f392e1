#include "syncopt/commands/whatif.hpp"

#include <cmath>
#include <mutex>
#include <sstream>

#include "syncopt/commands/gears.hpp"
#include "syncopt/commands/option_rules.hpp"
#include "syncopt/model/oil.hpp"
#include "syncopt/parallel/work_pool.hpp"

namespace syncopt::commands {

std::optional<OptionsError> WhatifOptions::problem() const {
  if (oil_temps_c.empty()) return OptionsError("oil_temps_c", "give at least one oil temperature [degC] beside the nominal one");
  return oil_temperatures_problem("oil_temps_c", oil_temps_c);
}

bool WhatifOptions::IsValid(std::string* why) const { return is_valid(problem(), why); }

WhatifResult whatif(const cases::CaseSet& set, const WhatifOptions& options, const RunControl& run) {
  if (const std::optional<OptionsError> p = options.problem()) throw *p;
  WhatifResult out;
  out.source = set.source;
  out.several_gears = set.gears.size() > 1;
  const std::vector<const model::Case*> gears = gears_of(set, options.gear);
  const double nominal_c = gears.front()->oil.temperature_k - model::kCelsiusToKelvin;
  out.temperatures_c = {nominal_c};
  for (double t : options.oil_temps_c)
    if (std::abs(t - nominal_c) > 1e-9) out.temperatures_c.push_back(t);
  const std::size_t n_t = out.temperatures_c.size();
  for (const model::Case* c : gears) out.gears.push_back({c, std::vector<design::TemperatureCheck>(n_t), set.address_of(c->gear.number)});
  // Every (gear, temperature) is independent: assessed, and its nearest fixes searched, on the pool.
  std::mutex lock;
  std::size_t done = 0;
  if (run.progress) run.progress(0, gears.size() * n_t, "");
  parallel::run_parallel(gears.size() * n_t, run.threads, [&](std::size_t i) {
    if (run.cancel) run.cancel->throw_if_cancelled();
    const model::Case& c = *gears[i / n_t];
    const double t_c = out.temperatures_c[i % n_t];
    out.gears[i / n_t].by_temperature[i % n_t] = design::check_at_temperature(c, t_c + model::kCelsiusToKelvin);
    if (run.progress) {
      std::ostringstream note;
      note << "gear " << c.gear.number << " at " << t_c << " degC done";
      std::lock_guard<std::mutex> hold(lock);
      run.progress(++done, gears.size() * n_t, note.str());
    }
  });
  return out;
}

} // namespace syncopt::commands
