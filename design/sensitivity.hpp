#pragma once
// Sensitivities of one gear's design (issue 11, section 4): the derivative and the elasticity of
// the objective and of every constraint margin with respect to the design variables and the
// uncertain parameters, each named by its case key. Margins of closed-form constraints are
// differentiated analytically with respect to the design variables; everything else by central
// differences, whose error is estimated from a second difference at twice the step.

#include <string>
#include <vector>

#include "syncopt/design/evaluation.hpp"

namespace syncopt::design {

struct MarginDerivative {
  std::string constraint;
  double derivative = 0; ///< d margin / d parameter, per the parameter's unit
  bool analytic = false;
};

struct ParameterSensitivity {
  std::string key;         ///< the case key, "cone.angle_deg"
  std::string unit;        ///< of the key, "deg"
  double value = 0;        ///< in the key's unit
  double step = 0;         ///< the difference step, in the key's unit
  bool one_sided = false;  ///< at an end of the key's accepted range
  double d_objective = 0;  ///< s per unit
  double error = 0;        ///< estimate of d_objective's error, s per unit
  /// (d objective / objective) / (d value / value); temperatures relative to absolute zero.
  double elasticity = 0;
  std::vector<MarginDerivative> d_margins; ///< every registry constraint, in its order
};

/// The margin that moves most per unit of the parameter; nullptr when none moves.
const MarginDerivative* most_affected(const ParameterSensitivity& p);

struct GearSensitivity {
  int gear = 0;
  Objective objective = Objective::Design;
  double objective_s = 0;
  std::vector<constraints::ConstraintResult> constraints; ///< at the design
  std::vector<ParameterSensitivity> parameters;           ///< largest |elasticity| first
};

/// The keys differentiated: the four design variables, then cone and chamfer friction, supply
/// pressure, oil temperature, reflected inertia, engine speed.
const std::vector<std::string>& sensitivity_keys();

/// `relative_step`: the step as a fraction of each value (of the key's range where the value is 0).
GearSensitivity sensitivity(const model::Case& c, Objective objective, int alignments, double relative_step = 1e-3);

} // namespace syncopt::design
