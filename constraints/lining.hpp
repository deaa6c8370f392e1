#pragma once
// The lining's life as constraints (docs/model.md section 18, (M57)-(M59)), judged only where the
// case has a [lining]: the cone worn to its end of life must still release, and over the design
// life the wear must leave the least reserve and the coating.

#include <vector>

#include "syncopt/constraints/constraint.hpp"
#include "syncopt/constraints/thermal.hpp"

namespace syncopt::constraints {

/// mu_C,S worn / sin(alpha) <= 1 - margin, the static friction risen by the deepest wear depth at
/// the end of life by wear (M58); closed form, with its gradient. Needs the case's [lining].
ConstraintResult cone_lock_end_of_life(const model::Case& c);

/// blocking (T_B / T_C <= 1 - margin at the low end of the scatter) of the synchroniser worn to its
/// end of life by wear (M63): its dynamic cone friction changed by lining.dynamic_friction_change_per_mm
/// times the deepest wear depth; closed form, gradient by central differences. Needs the case's
/// [lining]; without the change it equals blocking.
ConstraintResult blocking_end_of_life(const model::Case& c);

/// Where blocking_end_of_life is judged: a lining that gives its dynamic friction's change (without
/// one it would repeat blocking).
bool worn_friction_changes(const model::Case& c);

/// Where they apply: a lining, the gear's lining.engagements_per_km and vehicle.life_km (the
/// work per km is the count times the design shift's simulated cone work, (M59)).
bool wear_over_life_applies(const model::Case& c);

/// The axial reserve the design life uses <= new less least reserve (M59).
ConstraintResult wear_reserve(const model::Case& c, const std::vector<ShiftEvidence>& shifts);

/// The deepest surface's wear over the design life <= the coating's thickness (M59).
ConstraintResult coating(const model::Case& c, const std::vector<ShiftEvidence>& shifts);

/// The hot body's surface over the case's burst of design shifts (M60) <= lining.max_temperature_c,
/// as rises over the oil; applies where the lining gives the hot body and a burst (life::burst_given).
/// The detail names the shift at which the burst first passes the limit.
ConstraintResult ring_temperature(const model::Case& c, const std::vector<ShiftEvidence>& shifts);

} // namespace syncopt::constraints
