#pragma once
// The one list of every constraint a gear's design must satisfy. The gear assessment (`check`,
// `whatif`, the reports), the design problem the optimisers see and the tests all read it, so
// a constraint exists in one place: adding one is a new file and one line in registry.cpp.

#include <string_view>
#include <vector>

#include "syncopt/constraints/constraint.hpp"
#include "syncopt/constraints/thermal.hpp"
#include "syncopt/model/drag_map.hpp"

namespace syncopt::constraints {

/// What a constraint may weigh a design against: the design, its drag map and its simulated
/// shifts (the map and the shifts are empty where a constraint needs neither).
struct Evidence {
  const model::Case& design;
  const std::vector<model::DragMapPoint>& map;
  const std::vector<ShiftEvidence>& shifts;
};

/// What a constraint weighs a design against: the design alone (closed form, microseconds), its
/// drag map too, or simulated shifts (no analytic gradient).
enum class Needs { Design, DragMap, Shifts };

struct ConstraintSpec {
  std::string_view name;        ///< as in the JSON, the CSVs and the report
  std::string_view description; ///< one line, for the report and `check --json`
  std::string_view unit;        ///< of value and limit
  Needs needs = Needs::Design;
  bool simulated() const { return needs == Needs::Shifts; }
  /// The constraint as reported: its worst condition.
  ConstraintResult (*evaluate)(const Evidence&) = nullptr;
  /// The constraint's separate conditions (each result's `condition` names it); the optimiser
  /// sees those listed in `term_names`, in that order, as smooth margins (a variable's own
  /// bounds are left to its bounds). Null: the optimiser sees the constraint itself.
  std::vector<ConstraintResult> (*terms)(const Evidence&) = nullptr;
  std::vector<std::string_view> term_names;
  /// Whether a case is judged by it (the lining's constraints only where the case has one); null:
  /// every case.
  bool (*applies_to)(const model::Case&) = nullptr;
  bool applies(const model::Case& c) const { return !applies_to || applies_to(c); }
};

/// Every constraint, in report order.
const std::vector<ConstraintSpec>& registry();

/// Those that judge the case, in registry order: every list below is this one's.
std::vector<const ConstraintSpec*> constraints_for(const model::Case& c);

/// Those of constraints_for(c) that need the design alone (a study's per-sample margins).
std::vector<const ConstraintSpec*> design_only_constraints(const model::Case& c);

/// Every constraint evaluated, in registry order.
std::vector<ConstraintResult> evaluate_all(const Evidence& e);

/// Every constraint's separate conditions in registry order (its terms where it has them, each
/// result's `condition` naming it): a screen that moves one value sees a condition that is not
/// the worst one yet.
std::vector<ConstraintResult> all_conditions(const Evidence& e);

/// The optimiser's conditions in registry order: names, then margins (the same order).
std::vector<std::string> optimiser_condition_names(const model::Case& c);
std::vector<ConstraintResult> optimiser_conditions(const Evidence& e);

} // namespace syncopt::constraints
