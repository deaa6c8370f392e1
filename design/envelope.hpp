#pragma once
// The operating envelope of a gear (the case's [envelope], docs/decisions.md "Robust design"):
// the operating points a design must serve, each a shift into the gear at an engine speed, an
// oil temperature and a corner of the friction scatter, with its duty-cycle weight and the time
// within which every tooth alignment must engage.

#include <string>
#include <vector>

#include "syncopt/model/parameters.hpp"

namespace syncopt::design {

enum class FrictionCorner { Low, Nominal, High };
constexpr std::array<std::string_view, 3> enum_names(FrictionCorner) { return {"low", "nominal", "high"}; }
using common::choice_from;
using common::name_of;

struct EnvelopePoint {
  int gear = 0; ///< the gear engaged
  int previous_gear = 0;
  bool upshift = false;
  double engine_speed_rad_s = 0;
  double oil_temperature_k = 0;
  FrictionCorner friction = FrictionCorner::Nominal;
  double weight = 0;       ///< the points' weights sum to 1
  double time_limit_s = 0; ///< every alignment engages within this (t_max where the case sets none)
  bool cold = false;       ///< below envelope.cold_below_c: held to its time limit, not to the drag map's margins
  model::ShiftStart start; ///< where the sleeve starts (M47): neutral, or across from its other gear
  std::string label() const; ///< "5-4 downshift, 2000 rpm, 80 degC, low friction" (", across from gear 1" for a crossing)
};

/// The case's envelope for its gear; empty when the case has none. Shifts the DCT cannot make
/// into this gear (no gear there, or on the same input shaft) are left out.
std::vector<EnvelopePoint> envelope_points(const model::Case& c);

/// The design's shift at the point, without its friction corner: what its drag table depends on.
model::Case shift_at(const model::Case& design, const EnvelopePoint& p);

/// The design at the point: its shift, and cone and chamfer friction at the point's corner of
/// the scatter (constraints.friction_scatter).
model::Case case_at(const model::Case& design, const EnvelopePoint& p);

} // namespace syncopt::design
