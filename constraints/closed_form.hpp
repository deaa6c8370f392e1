#pragma once
// The closed-form constraints of model.md section 8, each with its analytic gradient:
// cone_lock, blocking and geometry depend on the design alone; sync_capacity, block_out and
// indexing weigh the design against a drag map (which does not depend on the design).

#include <vector>

#include "syncopt/constraints/constraint.hpp"
#include "syncopt/model/drag_map.hpp"

namespace syncopt::constraints {

/// mu_C,S / sin(alpha) <= 1 - margin at the nominal static friction (the cone must release).
ConstraintResult cone_lock(const model::Case& c);

/// T_B / T_C <= 1 - margin at the low end of the scatter of both frictions (no early unblocking).
ConstraintResult blocking(const model::Case& c);

/// max over the map of the opposing drag <= (1 - margin) T_C,max, T_C,max at low cone friction.
ConstraintResult sync_capacity(const model::Case& c, const std::vector<model::DragMapPoint>& map);

/// max over the map of T_D,theta at synchronism <= (1 - margin) k R_I (P_IN A_S - F_c), high chamfer friction.
ConstraintResult block_out(const model::Case& c, const std::vector<model::DragMapPoint>& map);

/// max over the map of |T_D| at synchronism <= (1 - margin) T_I,max (either flank, either sign).
ConstraintResult indexing(const model::Case& c, const std::vector<model::DragMapPoint>& map);

/// R_I / R_C within its range, each variable within its bounds, sleeve travel within the package:
/// the smallest of those margins (detail names it).
ConstraintResult geometry(const model::Case& c);

/// Each of geometry's conditions on its own (smooth, for the optimiser), detail naming it.
std::vector<ConstraintResult> geometry_terms(const model::Case& c);

/// The package (model.md section 14): the sleeve's outer radius inside the room across from the
/// input shaft, the innermost cone above the idler's hub, the side's axial length within its
/// room: the smallest of those margins.
ConstraintResult package(const model::Case& c);

/// P_IN A_S / (2 pi R_C w_cone sin(alpha)) <= the lining's allowed contact pressure (model.md (M41)).
ConstraintResult cone_pressure(const model::Case& c);

/// Each of package's conditions on its own, with its closed-form gradient.
std::vector<ConstraintResult> package_terms(const model::Case& c);

/// x_end, the sleeve's travel from neutral to the end of engagement (model.md (M38)), and
/// d x_end / d beta.
double sleeve_travel_m(const model::Case& c);
double sleeve_travel_derivative(const model::Case& c);

/// dk/dbeta of the chamfer factor k = (1 - mu tan b) / (tan b + mu).
double chamfer_factor_derivative(double angle_rad, double friction);

} // namespace syncopt::constraints
