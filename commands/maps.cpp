#include "syncopt/commands/maps.hpp"

#include "syncopt/model/synchroniser_laws.hpp"

namespace syncopt::commands {

// Nothing to refuse today: the gear is the case's to name (its error), the flag a yes or no.
std::optional<OptionsError> MapsOptions::problem() const { return std::nullopt; }

bool MapsOptions::IsValid(std::string* why) const { return is_valid(problem(), why); }

MapsResult maps(const cases::CaseSet& set, const MapsOptions& options, const RunControl& run) {
  if (const std::optional<OptionsError> p = options.problem()) throw *p;
  MapsResult out;
  out.source = set.source;
  out.gear = &set.gear(options.gear.value_or(set.default_gear));
  const model::Case& c = *out.gear;
  out.pi_cone = model::laws::pi_cone(c.cone);
  out.pi_index = model::laws::pi_index(c.chamfer, c.cone);
  out.radius_ratio = c.chamfer.pitch_radius_m / c.cone.mean_radius_m;
  if (!options.drag_of_every_gear) return out;
  if (run.progress) run.progress(0, set.gears.size(), "");
  std::size_t done = 0;
  for (const model::Case& g : set.gears) {
    if (run.cancel) run.cancel->throw_if_cancelled();
    const std::vector<model::DragMapPoint> map = model::drag_map(g, g.requirements.oil_temperatures_k, g.requirements.map_speeds);
    out.drag_points.insert(out.drag_points.end(), map.begin(), map.end());
    if (run.progress) run.progress(++done, set.gears.size(), "gear " + std::to_string(g.gear.number) + " done");
  }
  return out;
}

} // namespace syncopt::commands
