#pragma once
// Lining life by wear (docs/model.md section 18): the cone stack as friction surfaces, the work
// each takes, the depth it wears per joule and the axial wear reserve the stack uses, and over a
// duty's friction work per km the km until the reserve or a coating is gone.

#include <array>
#include <string_view>
#include <vector>

#include "syncopt/model/parameters.hpp"

namespace syncopt::life {

/// One friction pair of the stack (single cone: one; double: two; triple: three), innermost first.
struct FrictionSurface {
  double radius_m = 0;   ///< its mean radius, R_C + (i - (n_c - 1) / 2) lining.surface_step_mm (M51)
  double area_m2 = 0;    ///< 2 pi R_i w_cone
  double friction = 0;   ///< mu_i (the cone's, every surface alike until materials are per surface)
  double work_share = 0; ///< of the synchroniser's friction work: mu_i R_i / sum mu_j R_j (M51)
};

/// The stack's surfaces. Every surface carries the same axial force and slips at the same speed,
/// so each takes the work its friction torque mu_i F_A R_i / sin(alpha) does.
std::vector<FrictionSurface> friction_surfaces(const model::Case& c);

/// Wear per joule of the synchroniser's friction work (M52); needs the case's [lining].
struct WearRates {
  std::vector<double> depth_m_per_j; ///< each surface's wear depth, k_E share_i / A_i
  double reserve_m_per_j = 0;        ///< the axial travel it uses: sum of depth_i / sin(alpha)
};
WearRates wear_rates(const model::Case& c);

/// What ends the lining's life first.
enum class LifeEnd { Reserve, Coating };
constexpr std::array<std::string_view, 2> enum_names(LifeEnd) { return {"wear_reserve", "coating"}; }

/// The lining over a distance, at a friction work per km (M53).
struct LiningLife {
  double work_j_per_km = 0;
  double distance_m = 0;         ///< the distance judged (a life)
  double energy_j = 0;           ///< the friction work over it
  double reserve_used_m = 0;     ///< of the axial reserve, over it
  double reserve_left_m = 0;     ///< new less used (negative: worn past the reserve)
  double reserve_usable_m = 0;   ///< new less least: what the life may use
  double deepest_wear_m = 0;     ///< the surface that wears deepest, over it
  double coating_left_m = 0;     ///< thickness less the deepest wear (negative: worn through)
  double km_to_reserve = 0;      ///< to the least reserve; infinite without work
  double km_to_coating = 0;      ///< to the coating worn through
  double km_to_wear_out = 0;     ///< the sooner of the two
  LifeEnd ends_by = LifeEnd::Reserve;
  bool outlives() const { return km_to_wear_out * 1e3 >= distance_m; }
};
/// Throws std::invalid_argument for a case without [lining] (the loader requires it whole) or a
/// negative or non-finite work or distance: a caller's bug.
LiningLife lining_life(const model::Case& c, double friction_work_j_per_km, double distance_m);

/// The lining at the end of its life by wear, whatever the duty (every figure goes with the
/// work alone): the reserve at its least or the coating worn through, the sooner (M57).
struct WornOut {
  double energy_j = 0;       ///< the friction work that ends it
  double deepest_wear_m = 0; ///< the deepest surface's wear depth then
  double reserve_used_m = 0; ///< the axial reserve used then (all of the usable reserve where it ends the life)
  LifeEnd ends_by = LifeEnd::Reserve;
};
/// Throws std::invalid_argument for a case without a whole [lining].
WornOut worn_out(const model::Case& c);

/// The static cone friction after a wear depth h (M58): mu_C,S + lining.static_friction_rise_per_mm h,
/// the stand-in for the conformed error angle (docs/model.md section 18).
double worn_static_friction(const model::Case& c, double wear_depth_m);

/// The synchroniser at its end of life by wear (M62): the ring seated deeper by the reserve used,
/// so the sleeve meets it that much later (x_c + x_used) and has that much less second free travel
/// to the gear's teeth, which stay; its static friction risen (M58), its dynamic friction changed and
/// its lands widened by the deepest wear depth (M63). `teeth_reached`: the worn
/// ring has travelled past its second free travel (the design is then not simulated worn).
struct WornDesign {
  model::Case design;
  WornOut worn;
  bool teeth_reached = false;
};
WornDesign worn_design(const model::Case& c);

} // namespace syncopt::life
