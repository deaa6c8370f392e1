#pragma once
// The design variables of one gear (model.md section 9) as the optimisers and studies see them:
// engineering units (deg, mm), the case key each one is, its bounds from the case.

#include <string>
#include <vector>

#include "model/parameters.hpp"

namespace syncopt::design {

struct DesignVariable {
  std::string name;     ///< "cone_angle_deg"
  std::string case_key; ///< "cone.angle_deg"
  std::string unit;     ///< "deg"
  double lower = 0, upper = 0, value = 0; ///< in `unit`; value: the case's, clamped into the bounds
  double to_si = 1;     ///< SI per unit (rad per deg, m of radius per mm of diameter)
};

inline constexpr int kGeometryVariables = 4;

/// cone angle, mean cone diameter, chamfer angle, chamfer pitch diameter of `c`.
std::vector<DesignVariable> geometry_variables(const model::Case& c);

/// `c` with the four geometry variables set from `x` (in their units).
model::Case with_geometry(const model::Case& c, const std::vector<double>& x);

} // namespace syncopt::design
