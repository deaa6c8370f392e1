#include "syncopt/commands/life.hpp"

#include <cmath>

#include "syncopt/common/text.hpp"
#include "syncopt/constraints/assessment.hpp"
#include "syncopt/constraints/lining.hpp"
#include "syncopt/model/drag_torque.hpp"
#include "syncopt/model/engagement.hpp"

namespace syncopt::commands {

std::optional<OptionsError> LifeOptions::problem() const {
  if (!duty.cycle.empty() || !duty.counts.empty())
    if (const std::optional<OptionsError> p = duty.problem()) return p;
  if (distance_m) {
    const double km = *distance_m / 1e3;
    if (!(km >= kLifeDistanceKm.min && km <= kLifeDistanceKm.max))
      return OptionsError("distance_km", common::shortest_number(km) + " is outside the accepted range [" + common::shortest_number(kLifeDistanceKm.min) +
                                             ", " + common::shortest_number(kLifeDistanceKm.max) + "] " + kLifeDistanceKm.unit);
  }
  return std::nullopt;
}

bool LifeOptions::IsValid(std::string* why) const { return is_valid(problem(), why); }

std::optional<std::size_t> LifeResult::first_worn() const {
  std::optional<std::size_t> out;
  for (std::size_t i = 0; i < gears.size(); ++i) {
    const std::optional<life::LiningLife>& l = gears[i].lining;
    if (!l || l->outlives()) continue;
    if (!out || l->km_to_wear_out < gears[*out].lining->km_to_wear_out) out = i;
  }
  return out;
}

LifeResult life(const cases::CaseSet& set, const LifeOptions& options, const RunControl& run) {
  if (const std::optional<OptionsError> p = options.problem()) throw *p;
  bool lined = false;
  for (const model::Case& c : set.gears) lined = lined || c.lining.given();
  if (!lined)
    throw OptionsError("case", "the case " + set.source + " has no [lining] on any gear: a life needs the lining's wear coefficient, coating "
                               "and wear reserve (docs/model.md section 18)");
  LifeResult out;
  out.source = set.source;
  out.distance_from_case = !options.distance_m;
  if (options.distance_m) out.distance_m = *options.distance_m;
  else if (set.gears.front().vehicle.life_distance_m) out.distance_m = *set.gears.front().vehicle.life_distance_m;
  else
    throw OptionsError("distance_km", "the case " + set.source + " sets no vehicle.life_km: give the distance to judge the life over");
  out.per_gear_counts = options.duty.cycle.empty() && options.duty.counts.empty();
  if (!out.per_gear_counts) out.duty = duty(set, options.duty, run);
  // A simulated shift of a gear (its design shift, or the worn one), checking for cancellation first.
  auto simulate = [&](const model::Case& shift) {
    if (run.cancel) run.cancel->throw_if_cancelled();
    return model::EngagementSimulator(shift, *model::make_shift_drag(shift)).simulate();
  };
  for (const model::Case& c : set.gears) {
    GearLife gl;
    std::optional<model::EngagementResult> design_shift; // simulated once, where a count or the burst needs it
    gl.gear = c.gear.number;
    if (const cases::Synchroniser* s = set.synchroniser_of(gl.gear)) gl.synchroniser = s->name;
    if (!out.per_gear_counts) {
      const GearDuty& g = out.duty.gears.at(static_cast<std::size_t>(gl.gear - 1));
      gl.engagements_per_km = g.up_per_km + g.down_per_km;
      gl.friction_work_j_per_km = g.friction_work_j_per_km;
      gl.unsynchronised = g.unsynchronised;
    } else if (c.lining.given()) {
      if (!c.lining.engagements_per_km)
        throw OptionsError("cycle", "gear " + std::to_string(gl.gear) + " sets no lining.engagements_per_km: give a drive cycle (or counts), or "
                                    "each lined gear's engagements per km");
      // Each engagement as the design shift: its simulated cone work (all phases).
      design_shift = simulate(c);
      gl.engagements_per_km = *c.lining.engagements_per_km;
      if (design_shift->outcome == model::Outcome::Engaged) gl.friction_work_j_per_km = gl.engagements_per_km * design_shift->friction_work_j;
      else gl.unsynchronised = 1;
    }
    if (c.lining.given()) {
      gl.surfaces = life::friction_surfaces(c);
      gl.lining = life::lining_life(c, gl.friction_work_j_per_km, out.distance_m);
      gl.worn_lock = constraints::cone_lock_end_of_life(c);
      const life::WornDesign worn = life::worn_design(c);
      gl.worn_teeth_reached = worn.teeth_reached;
      gl.worn_blocking = constraints::blocking_end_of_life(c);
      if (!worn.teeth_reached) gl.worn_shift = simulate(worn.design);
    }
    if (life::burst_given(c)) {
      if (!design_shift) design_shift = simulate(c);
      const std::vector<constraints::ShiftEvidence> shift = {constraints::evidence_of("design shift " + constraints::shift_name(c), c, *design_shift)};
      gl.ring_temperature = constraints::ring_temperature(c, shift);
      if (model::given(design_shift->sync_time_s)) gl.burst = life::design_shift_burst(c, *design_shift);
    }
    out.gears.push_back(std::move(gl));
  }
  return out;
}

} // namespace syncopt::commands
