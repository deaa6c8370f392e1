#include "syncopt/constraints/registry.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "syncopt/constraints/closed_form.hpp"
#include "syncopt/constraints/lining.hpp"
#include "syncopt/constraints/names.hpp"
#include "syncopt/life/burst.hpp"

namespace syncopt::constraints {
const std::vector<ConstraintSpec>& registry() {
  // clang-format off
  static const std::vector<ConstraintSpec> specs = {
      {names::kConeLock, "the cone must release: mu_C,S / sin(alpha) below 1 less the lock margin", "", Needs::Design,
       [](const Evidence& e) { return cone_lock(e.design); }, nullptr, {}},
      {names::kBlocking, "no early unblocking: T_B / T_C below 1 less the margin at low friction", "", Needs::Design,
       [](const Evidence& e) { return blocking(e.design); }, nullptr, {}},
      {names::kSyncCapacity, "the cone overcomes the largest opposing drag of the map", "N m", Needs::DragMap,
       [](const Evidence& e) { return sync_capacity(e.design, e.map); }, nullptr, {}},
      {names::kBlockOut, "the chamfer overcomes the drag at synchronism (unblocking)", "N m", Needs::DragMap,
       [](const Evidence& e) { return block_out(e.design, e.map); }, nullptr, {}},
      {names::kIndexing, "the chamfer indexes the gear against |T_D| at synchronism", "N m", Needs::DragMap,
       [](const Evidence& e) { return indexing(e.design, e.map); }, nullptr, {}},
      {names::kGeometry, "R_I / R_C in its range, variables in their bounds, sleeve travel in the package", "m, rad or 1", Needs::Design,
       [](const Evidence& e) { return geometry(e.design); },
       [](const Evidence& e) { return geometry_terms(e.design); },
       {"radius_ratio_min", "radius_ratio_max", "sleeve_travel"}},
      {names::kPackage, "the synchroniser fits the gearbox: sleeve below the input shaft, cones above the hub, the side within its axial room", "m", Needs::Design,
       [](const Evidence& e) { return package(e.design); },
       [](const Evidence& e) { return package_terms(e.design); },
       {"package_outer_radius", "package_inner_radius", "package_axial"}},
      {names::kConePressure, "the lining carries the cone's contact pressure at the actuator's full force", "N/mm^2", Needs::Design,
       [](const Evidence& e) { return cone_pressure(e.design); }, nullptr, {}},
      {names::kThermal, "specific friction work and power per cone surface within the ring's limits", "J/m^2 or W/m^2", Needs::Shifts,
       [](const Evidence& e) { return thermal(e.design, e.shifts); }, nullptr, {}},
      {names::kConeLockEndOfLife, "the cone worn to its end of life must release: mu_C,S risen by the wear / sin(alpha) below 1 less the lock margin", "", Needs::Design,
       [](const Evidence& e) { return cone_lock_end_of_life(e.design); }, nullptr, {}, [](const model::Case& c) { return c.lining.given(); }},
      {names::kBlockingEndOfLife, "the ring worn to its end of life still blocks: T_B / T_C at the worn dynamic friction below 1 less the blocking margin", "", Needs::Design,
       [](const Evidence& e) { return blocking_end_of_life(e.design); }, nullptr, {}, worn_friction_changes},
      {names::kWearReserve, "the design life's wear leaves the least axial reserve", "m", Needs::Shifts,
       [](const Evidence& e) { return wear_reserve(e.design, e.shifts); }, nullptr, {}, wear_over_life_applies},
      {names::kCoating, "the design life's wear leaves the coating", "m", Needs::Shifts,
       [](const Evidence& e) { return coating(e.design, e.shifts); }, nullptr, {}, wear_over_life_applies},
      {names::kRingTemperature, "the hot friction body's surface stays below the lining's limit over the case's burst of design shifts", "K", Needs::Shifts,
       [](const Evidence& e) { return ring_temperature(e.design, e.shifts); }, nullptr, {}, life::burst_given},
  };
  // clang-format on
  return specs;
}

std::vector<const ConstraintSpec*> constraints_for(const model::Case& c) {
  std::vector<const ConstraintSpec*> out;
  for (const ConstraintSpec& s : registry())
    if (s.applies(c)) out.push_back(&s);
  return out;
}

std::vector<const ConstraintSpec*> design_only_constraints(const model::Case& c) {
  std::vector<const ConstraintSpec*> out;
  for (const ConstraintSpec* s : constraints_for(c))
    if (s->needs == Needs::Design) out.push_back(s);
  return out;
}

std::vector<ConstraintResult> evaluate_all(const Evidence& e) {
  std::vector<ConstraintResult> out;
  for (const ConstraintSpec* s : constraints_for(e.design)) out.push_back(s->evaluate(e));
  return out;
}

std::vector<ConstraintResult> all_conditions(const Evidence& e) {
  std::vector<ConstraintResult> out;
  for (const ConstraintSpec* s : constraints_for(e.design)) {
    if (!s->terms) {
      out.push_back(s->evaluate(e));
      continue;
    }
    for (ConstraintResult& r : s->terms(e)) out.push_back(std::move(r));
  }
  return out;
}

std::vector<std::string> optimiser_condition_names(const model::Case& c) {
  std::vector<std::string> out;
  for (const ConstraintSpec* s : constraints_for(c)) {
    if (!s->terms) out.emplace_back(s->name);
    for (std::string_view t : s->term_names) out.emplace_back(t);
  }
  return out;
}

std::vector<ConstraintResult> optimiser_conditions(const Evidence& e) {
  std::vector<ConstraintResult> out;
  for (const ConstraintSpec* s : constraints_for(e.design)) {
    if (!s->terms) {
      out.push_back(s->evaluate(e));
      continue;
    }
    const std::vector<ConstraintResult> terms = s->terms(e);
    for (std::string_view name : s->term_names) {
      auto it = std::find_if(terms.begin(), terms.end(), [&](const ConstraintResult& r) { return r.condition == name; });
      if (it == terms.end()) throw std::logic_error("constraint " + std::string(s->name) + " has no condition " + std::string(name));
      out.push_back(*it);
    }
  }
  return out;
}

} // namespace syncopt::constraints
