#pragma once
// A gear's whole assessment: its drag map, its simulated shifts and every constraint, with a
// verdict. This is what `syncopt check`, `whatif` and the optimiser's re-check read.

#include <vector>

#include "constraints/closed_form.hpp"
#include "constraints/thermal.hpp"
#include "model/drag_map.hpp"

namespace syncopt::constraints {

struct GearAssessment {
  model::Case design;
  std::vector<model::DragMapPoint> map;
  std::vector<ShiftEvidence> shifts; ///< [0]: the design shift
  std::vector<ConstraintResult> constraints;
  bool feasible = false;              ///< every constraint satisfied and the design shift engaged
  double engagement_time_s = model::kNotGiven; ///< of the design shift
};

/// Every constraint of the registry (constraints/registry.hpp) from a map and simulated shifts.
std::vector<ConstraintResult> evaluate_constraints(const model::Case& c, const std::vector<model::DragMapPoint>& map,
                                                   const std::vector<ShiftEvidence>& shifts);

/// The case's shift at another engine speed and oil temperature: it starts from that shift's idle
/// equilibrium (a constant-drag case keeps its given initial slip).
model::Case at_operating_point(const model::Case& c, double engine_rad_s, double oil_temperature_k);

/// The design shift (and the case's severe shift) at one oil temperature, simulated.
std::vector<ShiftEvidence> simulate_design_shifts(const model::Case& c, double oil_temperature_k);

/// Builds the gear's drag map over `oil_temperatures_k` (empty: the case's), simulates its design
/// shifts at the case's oil temperature, and evaluates every constraint.
GearAssessment assess_gear(const model::Case& c, const std::vector<double>& oil_temperatures_k = {});

/// The same with a drag map already built (it does not depend on the design), the design shifts
/// simulated at `oil_temperature_k`: what a study that varies the design calls.
GearAssessment assess_design(const model::Case& c, std::vector<model::DragMapPoint> map, double oil_temperature_k);

} // namespace syncopt::constraints
