#pragma once
// Thermal load of the ring (model.md section 8, beyond the paper): the specific friction work
// and the mean specific friction power per cone surface, from simulated engagements (the gear's
// design shift and any severe shift the case lists), against the ring material's limits.

#include <string>
#include <vector>

#include "syncopt/constraints/constraint.hpp"
#include "syncopt/model/engagement.hpp"

namespace syncopt::constraints {

struct ShiftEvidence {
  std::string what;            ///< "design shift 5-4", "severe shift 5-4"
  int previous_gear = 0;
  double engine_speed_rpm = 0;
  double oil_temp_c = 0;
  model::EngagementResult result;
};

/// The worse of work and power over every shift; no gradient (it needs a simulation).
ConstraintResult thermal(const model::Case& c, const std::vector<ShiftEvidence>& shifts);

} // namespace syncopt::constraints
