#pragma once
// The design variables of one gear (model.md section 9) as the optimisers and studies see them:
// the rows of the design-variable table (model/design_variables.hpp) in engineering units
// (deg, mm), with this case's bounds and value.

#include <string>
#include <vector>

#include "syncopt/model/parameters.hpp"

namespace syncopt::design {

struct BoundedVariable {
  const model::DesignVariableInfo* info = nullptr; ///< the table's row: name, case key, unit, step
  double lower = 0, upper = 0, value = 0;          ///< in the row's unit; value: the case's, clamped into the bounds
  std::string name() const { return std::string(info->name); }
  std::string unit() const { return std::string(info->unit); }
  double to_si() const { return info->si_per_unit; }
};

inline constexpr int kGeometryVariables = static_cast<int>(model::kDesignVariableCount);

/// Every design variable of `c`, in the table's order.
std::vector<BoundedVariable> geometry_variables(const model::Case& c);

/// `c` with the design variables set from `x` (in their units, the table's order).
model::Case with_geometry(const model::Case& c, const std::vector<double>& x);

} // namespace syncopt::design
