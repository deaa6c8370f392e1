#pragma once
// What each limit costs (issue 22, item 2; model.md (M33)). At a gear's optimum (Ipopt, which
// gives the constraints' multipliers): each active condition's multiplier, checked by re-solving
// with that condition's required margin raised and lowered; each bound the optimum sits on,
// moved out and in by a step and re-solved; and candidates outside the geometry (supply pressure,
// chamfer friction, one more cone) re-solved the same way. Where no design in the bounds is
// feasible: the design of least total violation and what stays violated there.

#include <optional>
#include <string>
#include <vector>

#include "syncopt/design/evaluation.hpp"
#include "syncopt/optim/solve.hpp"

namespace syncopt::design {

struct Price {
  enum class Kind { Condition, Bound, Parameter };
  Kind kind = Kind::Parameter;
  std::string what;    ///< "cone_lock", "bounds.cone_diameter_max_mm", "actuator.supply_pressure_bar", "cone.count"
  double step = 0;     ///< the change priced, in `unit` (a condition: of its required margin, 0.01 = 1 %)
  std::string unit;
  /// The optimum's change per `step` (negative: faster), by re-solving at +step and -step
  /// (one-sided where only one solves feasibly); absent where neither does.
  std::optional<double> change_s;
  bool one_sided = false;
  std::optional<double> multiplier_change_s; ///< a condition's: Ipopt's multiplier times `step`
  std::string note;    ///< why a change is absent
};

/// What one change beyond the bounds or the geometry restores of the violated margins there.
struct MarginRelief {
  std::string what;  ///< "bounds.cone_diameter_max_mm", "actuator.supply_pressure_bar", "cone.count"
  double step = 0;
  std::string unit;
  std::vector<std::pair<std::string, double>> changes; ///< each violated condition's margin change per step
};

/// The design of least total violation over the bounds: each violated condition's margin.
struct LeastViolation {
  std::vector<double> x; ///< every design variable in its unit
  std::vector<std::pair<std::string, double>> violated;
  double total = 0;      ///< sum of squared shortfalls
  std::vector<MarginRelief> reliefs; ///< the bounds it sits on, moved out, and the candidates outside the geometry
};

struct GearPrices {
  int gear = 0;
  Objective objective = Objective::Design;
  bool feasible = false;             ///< Ipopt found a feasible optimum
  std::vector<double> x;             ///< the optimum, every design variable in its unit
  std::vector<std::string> variables;///< their names
  double optimum_s = 0;
  double case_s = 0;                 ///< the case's own design, same objective
  std::vector<Price> prices;         ///< conditions, bounds, then parameters
  std::optional<LeastViolation> least; ///< where no feasible optimum was found
};

struct PriceOptions {
  int alignments = 8;
  int max_evaluations = 300;
  double margin_step = 0.01;   ///< a condition's required margin, +-
  double active_margin = 2e-3; ///< a condition with less margin is active (docs/decisions.md)
  int threads = 1;             ///< the re-solves
};

GearPrices gear_prices(const model::Case& c, Objective objective, const PriceOptions& options);

} // namespace syncopt::design
