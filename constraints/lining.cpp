#include "syncopt/constraints/lining.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "syncopt/constraints/closed_form.hpp"
#include "syncopt/constraints/names.hpp"
#include "syncopt/life/burst.hpp"
#include "syncopt/life/wear.hpp"
#include "syncopt/model/oil.hpp"

namespace syncopt::constraints {
namespace {

double worn_lock_ratio(const model::Case& c) {
  return life::worn_static_friction(c, life::worn_out(c).deepest_wear_m) / std::sin(c.cone.angle_rad);
}

double worn_blocking_ratio(const model::Case& c) {
  return blocking(life::worn_design(c).design).value;
}

// Central differences of a closed form in each design variable, as a margin's gradient: the wear
// depth at the end goes with sin(alpha) and the surfaces' radii, so no variable's effect is a
// one-liner; the forms are smooth and cheap.
Gradient central_gradient(const model::Case& c, double (*ratio)(const model::Case&), double limit) {
  Gradient g;
  for (const model::DesignVariableInfo& v : model::design_variables()) {
    model::Case lo = c, hi = c;
    const double x = v.si(lo);
    const double h = 1e-6 * std::max(std::abs(x), 1e-3);
    v.si(lo) = x - h;
    v.si(hi) = x + h;
    g[v.id] = -(ratio(hi) - ratio(lo)) / (2 * h) / limit;
  }
  return g;
}

std::string mm(double m) {
  std::ostringstream os;
  os.precision(4);
  os << m * 1e3 << " mm";
  return os.str();
}

// The design shift's evidence (check and the optimiser list it first, by that name).
const ShiftEvidence* design_shift(const std::vector<ShiftEvidence>& shifts) {
  auto it = std::find_if(shifts.begin(), shifts.end(), [](const ShiftEvidence& s) { return s.what.rfind("design shift", 0) == 0; });
  return it == shifts.end() ? nullptr : &*it;
}

WorstPoint where_of(const model::Case& c, const ShiftEvidence& s, std::string what) {
  WorstPoint w;
  w.previous_gear = s.previous_gear;
  w.upshift = s.previous_gear < c.gear.number;
  w.engine_speed_rpm = s.engine_speed_rpm;
  w.oil_temp_c = s.oil_temp_c;
  w.what = std::move(what);
  return w;
}

// The lining over the design life at the design shift's work times the gear's count, or nothing
// where that shift did not engage (its own conditions fail the design then).
std::optional<life::LiningLife> life_of(const model::Case& c, const std::vector<ShiftEvidence>& shifts, WorstPoint& where) {
  const ShiftEvidence* s = design_shift(shifts);
  if (!s || s->result.outcome != model::Outcome::Engaged) return std::nullopt; // as `life` counts a design shift
  where = where_of(c, *s, s->what);
  return life::lining_life(c, *c.lining.engagements_per_km * s->result.friction_work_j, *c.vehicle.life_distance_m);
}

ConstraintResult not_synchronised(std::string_view name) {
  ConstraintResult r;
  r.name = name;
  r.margin = 1.0;
  r.unit = "m";
  r.detail = "the design shift did not engage (its own conditions fail the design)";
  return r;
}

std::string over_life(const model::Case& c) {
  std::ostringstream os;
  os << *c.lining.engagements_per_km << " engagements/km as the design shift over " << *c.vehicle.life_distance_m / 1e3 << " km";
  return os.str();
}

// One condition of the design life's wear: value(life) <= limit, at the design shift.
ConstraintResult over_the_life(std::string_view name, const model::Case& c, const std::vector<ShiftEvidence>& shifts,
                               double (*value)(const life::LiningLife&), double limit, const std::string& what) {
  WorstPoint where;
  const std::optional<life::LiningLife> l = life_of(c, shifts, where);
  if (!l) return not_synchronised(name);
  ConstraintResult r;
  r.name = name;
  r.value = value(*l);
  r.limit = limit;
  r.margin = margin_of(r.value, r.limit);
  r.unit = "m";
  r.detail = what + ", " + over_life(c);
  r.worst = where;
  return r;
}
} // namespace

ConstraintResult cone_lock_end_of_life(const model::Case& c) {
  const life::WornOut worn = life::worn_out(c);
  const double mu = life::worn_static_friction(c, worn.deepest_wear_m);
  ConstraintResult r;
  r.name = names::kConeLockEndOfLife;
  r.value = mu / std::sin(c.cone.angle_rad);
  r.limit = 1.0 - c.requirements.lock_margin;
  r.margin = margin_of(r.value, r.limit);
  std::ostringstream os;
  os.precision(4);
  os << "mu_C,S worn to " << mu << " by " << mm(worn.deepest_wear_m) << " of wear ("
     << (worn.ends_by == life::LifeEnd::Reserve ? "the reserve at its least" : "the coating worn through") << ") / sin(alpha)";
  r.detail = os.str();
  r.gradient = central_gradient(c, worn_lock_ratio, r.limit);
  return r;
}

bool worn_friction_changes(const model::Case& c) {
  return c.lining.given() && c.lining.dynamic_friction_change_per_m.has_value();
}

ConstraintResult blocking_end_of_life(const model::Case& c) {
  const life::WornDesign worn = life::worn_design(c);
  ConstraintResult r = blocking(worn.design);
  r.name = names::kBlockingEndOfLife;
  std::ostringstream os;
  os.precision(4);
  os << "T_B / T_C at the low end of the scatter, mu_C worn to " << worn.design.cone.friction_dynamic << " by " << mm(worn.worn.deepest_wear_m)
     << " of wear";
  r.detail = os.str();
  r.gradient = central_gradient(c, worn_blocking_ratio, r.limit);
  return r;
}

bool wear_over_life_applies(const model::Case& c) {
  return c.lining.given() && c.lining.engagements_per_km.has_value() && c.vehicle.life_distance_m.has_value();
}


ConstraintResult wear_reserve(const model::Case& c, const std::vector<ShiftEvidence>& shifts) {
  return over_the_life(names::kWearReserve, c, shifts, [](const life::LiningLife& l) { return l.reserve_used_m; },
                       *c.lining.reserve_new_m - *c.lining.reserve_min_m, "axial wear reserve used (least left " + mm(*c.lining.reserve_min_m) + ")");
}

ConstraintResult coating(const model::Case& c, const std::vector<ShiftEvidence>& shifts) {
  return over_the_life(names::kCoating, c, shifts, [](const life::LiningLife& l) { return l.deepest_wear_m; }, *c.lining.coating_thickness_m,
                       "deepest surface's wear depth");
}

ConstraintResult ring_temperature(const model::Case& c, const std::vector<ShiftEvidence>& shifts) {
  const ShiftEvidence* s = design_shift(shifts);
  if (!s || !model::given(s->result.sync_time_s)) {
    ConstraintResult r = not_synchronised(names::kRingTemperature);
    r.unit = "K";
    return r;
  }
  const life::DesignShiftBurst b = life::design_shift_burst(c, s->result);
  const life::BurstShift& last = b.temperatures.shifts.back(); // the bulk only grows over equal shifts
  ConstraintResult r;
  r.name = names::kRingTemperature;
  r.value = b.temperatures.peak_k - b.oil_k;
  r.limit = b.limit_k - b.oil_k;
  r.margin = margin_of(r.value, r.limit);
  r.unit = "K";
  std::ostringstream os;
  os << std::fixed << std::setprecision(1) << "hot body's surface over " << b.shifts << " design shifts every " << b.interval_s << " s: peak "
     << b.temperatures.peak_k - model::kCelsiusToKelvin << " degC (bulk " << last.bulk_before_k - model::kCelsiusToKelvin << " degC + flash " << b.flash_k
     << " K), limit " << b.limit_k - model::kCelsiusToKelvin << " degC";
  if (b.temperatures.first_over) os << "; passes it at shift " << *b.temperatures.first_over;
  r.detail = os.str();
  r.worst = where_of(c, *s, s->what + (b.temperatures.first_over ? ", burst shift " + std::to_string(*b.temperatures.first_over) : ", burst"));
  return r;
}

} // namespace syncopt::constraints
