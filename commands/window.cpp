#include "syncopt/commands/window.hpp"

#include "syncopt/commands/gears.hpp"

namespace syncopt::commands {

std::optional<OptionsError> WindowOptions::problem() const {
  std::size_t ix = 0, iy = 0;
  try {
    ix = design::design_variable_index(x);
  } catch (const common::InputError& e) {
    return OptionsError("x", e.why());
  }
  try {
    iy = design::design_variable_index(y);
  } catch (const common::InputError& e) {
    return OptionsError("y", e.why());
  }
  if (ix == iy) return OptionsError("y", "the two design variables must differ");
  if (fine < 5 || fine > 401) return OptionsError("fine", std::to_string(fine) + " is outside [5, 401]");
  if (coarse < 3 || coarse > 41) return OptionsError("coarse", std::to_string(coarse) + " is outside [3, 41]");
  return std::nullopt;
}

bool WindowOptions::IsValid(std::string* why) const { return is_valid(problem(), why); }

WindowResult window(const cases::CaseSet& set, const WindowOptions& options, const RunControl& run) {
  if (const std::optional<OptionsError> p = options.problem()) throw *p;
  design::WindowOptions w;
  w.fine = options.fine;
  w.coarse = options.coarse;
  w.markers = options.markers;
  w.solver.max_evaluations = 200;
  w.threads = run.threads;
  const std::size_t x = design::design_variable_index(options.x), y = design::design_variable_index(options.y);
  const std::vector<const model::Case*> gears = gears_of(set, options.gear);
  WindowResult out{set.source, options, {}};
  if (run.progress) run.progress(0, gears.size(), "");
  for (const model::Case* g : gears) {
    if (run.cancel) run.cancel->throw_if_cancelled();
    out.windows.push_back(design::design_window(*g, x, y, w));
    if (run.progress) run.progress(out.windows.size(), gears.size(), "gear " + std::to_string(g->gear.number) + " done");
  }
  return out;
}

} // namespace syncopt::commands
