#pragma once
// The smallest evaluated change of each kind that makes a failing gear feasible: more cones, a
// more acute or a blunter chamfer, a larger cone (the chamfer keeping its radius ratio), a larger
// chamfer pitch circle alone, and, when none of these alone does it, cone count, chamfer angle and
// cone size at their bounds together. What `whatif` prints and the report's verdict banner offers
// as the fix.

#include <optional>
#include <string>
#include <vector>

#include "constraints/assessment.hpp"

namespace syncopt::design {

struct RestoringChange {
  std::string change; ///< "cone.count = 2", "chamfer.angle_deg = 56", ...; or why none was found
  bool found = false;
  std::optional<double> engagement_time_s;
};

/// The checks a gear fails: constraint names, and "simulation: <outcome>" for the design shift.
std::vector<std::string> failing_checks(const constraints::GearAssessment& a);

/// Each kind's first feasible step, with `map` (built at `oil_temperature_k`) as the drag.
std::vector<RestoringChange> restoring_changes(const model::Case& c, const std::vector<model::DragMapPoint>& map,
                                               double oil_temperature_k);

} // namespace syncopt::design
