#include "syncopt/design/variables.hpp"

#include <algorithm>

#include "syncopt/model/design_variables.hpp"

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
  return model::with_design(c, model::DesignVector::from_units(x));
}

} // namespace syncopt::design
