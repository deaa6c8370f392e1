#include "syncopt/design/variables.hpp"

#include <algorithm>

#include "syncopt/constraints/constraint.hpp"

namespace syncopt::design {

std::vector<BoundedVariable> geometry_variables(const model::Case& c) {
  std::vector<BoundedVariable> out;
  for (const model::DesignVariableInfo& v : model::design_variables()) {
    const double lo = c.bounds.min(v.id), hi = c.bounds.max(v.id);
    out.push_back({&v, lo / v.si_per_unit, hi / v.si_per_unit, std::clamp(model::value_si(c, v.id), lo, hi) / v.si_per_unit});
  }
  return out;
}

model::Case with_geometry(const model::Case& c, const std::vector<double>& x) {
  constraints::DesignVariables si;
  for (const model::DesignVariableInfo& v : model::design_variables()) si[v.id] = x.at(model::index_of(v.id)) * v.si_per_unit;
  return constraints::with_design(c, si);
}

} // namespace syncopt::design
