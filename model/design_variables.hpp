#pragma once
// The one table of a gear's continuous design variables (model.md section 9): what each is
// called in outputs and in the case file, its unit, the keys and accepted range of its bounds,
// its manufacturing step and where it lives in a Case. The schema, the bounds' cross-check, the
// geometry constraint, the closed-form gradients, the optimiser's variables, rounding, the JSON
// and CSV columns, pareto and the report read it; a new variable is one row here, its field in
// the Case, and its physics (each closed-form gradient's entry).

#include <array>
#include <cstddef>
#include <string_view>
#include <vector>

namespace syncopt::model {

struct Case;

/// In the table's order: the optimiser's x, a Gradient's entries and the output columns follow it.
enum class DesignVariable { ConeAngle, ConeRadius, ChamferAngle, ChamferRadius };
inline constexpr std::size_t kDesignVariableCount = 4;

constexpr std::size_t index_of(DesignVariable v) { return static_cast<std::size_t>(v); }

struct DesignVariableInfo {
  DesignVariable id;
  std::string_view name;       ///< output column and JSON key: "cone_angle_deg"
  std::string_view case_key;   ///< "cone.angle_deg"
  std::string_view min_key;    ///< "bounds.cone_angle_min_deg"
  std::string_view max_key;    ///< "bounds.cone_angle_max_deg"
  std::string_view unit;       ///< of name, case_key and the bounds' keys: "deg"
  double si_per_unit;          ///< rad per deg; m of radius per mm of diameter
  std::string_view si_unit;    ///< "rad"
  std::string_view symbol;     ///< "alpha"
  std::string_view quantity;   ///< as the file states it: "mean cone diameter"
  std::string_view si_quantity;///< as the model holds it: "cone radius" (the geometry conditions' words)
  std::string_view condition;  ///< the geometry conditions' stem: "cone_radius" -> cone_radius_min, _max
  std::string_view meaning;    ///< the case key's one line: "mean cone diameter 2 R_C"
  double range_min;            ///< accepted range of the value and its bounds, in unit
  bool range_min_open;
  double range_max;            ///< closed
  double manufacturing_step;   ///< in unit: the grid a rounded design lies on
  std::string_view heading;    ///< text tables' column: "alpha [deg]"
  int digits;                  ///< decimals in text tables
  double& (*si)(Case&);        ///< the value in the Case, SI
};

/// Every design variable, in DesignVariable order.
const std::array<DesignVariableInfo, kDesignVariableCount>& design_variables();

inline const DesignVariableInfo& info_of(DesignVariable v) { return design_variables()[index_of(v)]; }

/// The SI value of `v` in `c`.
double value_si(const Case& c, DesignVariable v);

/// A gear's design: the table's variables, SI, in its order. The one type for these numbers: the
/// constraints' closed forms read it, the optimisers' x (in the table's units) converts to it.
struct DesignVector {
  std::array<double, kDesignVariableCount> si{};
  double& operator[](DesignVariable v) { return si[index_of(v)]; }
  double operator[](DesignVariable v) const { return si[index_of(v)]; }
  /// From values in the table's units (deg, mm of diameter), in its order; at least
  /// kDesignVariableCount of them (std::out_of_range otherwise).
  static DesignVector from_units(const std::vector<double>& x);
};

DesignVector design_of(const Case& c);
Case with_design(Case c, const DesignVector& x);

} // namespace syncopt::model
