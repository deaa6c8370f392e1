#include "syncopt/constraints/constraint.hpp"

namespace syncopt::constraints {

DesignVariables design_of(const model::Case& c) {
  DesignVariables x;
  for (const model::DesignVariableInfo& v : model::design_variables()) x[v.id] = model::value_si(c, v.id);
  return x;
}

model::Case with_design(model::Case c, const DesignVariables& x) {
  for (const model::DesignVariableInfo& v : model::design_variables()) v.si(c) = x[v.id];
  return c;
}

} // namespace syncopt::constraints
