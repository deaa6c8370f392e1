#include "syncopt/design/envelope.hpp"
#include "syncopt/common/input_error.hpp"

#include <cmath>
#include <numeric>
#include <stdexcept>
#include <sstream>

#include "syncopt/constraints/assessment.hpp"
#include "syncopt/model/drag_map.hpp"
#include "syncopt/model/envelope_weights.hpp"
#include "syncopt/model/oil.hpp"

namespace syncopt::design {

std::string EnvelopePoint::label() const {
  std::ostringstream os;
  os << previous_gear << "-" << gear << (upshift ? " upshift" : " downshift") << ", " << engine_speed_rad_s * model::kRpmPerRadS
     << " rpm, " << oil_temperature_k - model::kCelsiusToKelvin << " degC, " << name_of(friction) << " friction";
  if (start.from_gear != 0) os << ", across from gear " << start.from_gear;
  return os.str();
}

std::vector<EnvelopePoint> envelope_points(const model::Case& c) {
  const model::OperatingEnvelope& e = c.envelope;
  std::vector<EnvelopePoint> points;
  if (e.empty()) return points;
  // The loader refuses such an envelope with the key to blame; a case built in code is told too.
  if (const auto problem = model::envelope_problem(c))
    throw common::InputError("", "gear " + std::to_string(c.gear.number) + ": " + problem->key + ": " + problem->message);
  std::vector<FrictionCorner> corners = {FrictionCorner::Nominal};
  if (e.friction == model::FrictionSelection::Ends) corners = {FrictionCorner::Low, FrictionCorner::High};
  if (e.friction == model::FrictionSelection::All) corners = {FrictionCorner::Low, FrictionCorner::Nominal, FrictionCorner::High};
  const std::vector<double> temperature_weights = model::normalised_weights(e.temperature_weights, e.oil_temperatures_k.size());
  const std::vector<double> speed_weights = model::normalised_weights(e.speed_weights, e.engine_speeds_rad_s.size());
  for (const model::EnvelopeShift& shift : model::envelope_shifts(c)) {
    for (std::size_t t = 0; t < e.oil_temperatures_k.size(); ++t)
      for (std::size_t s = 0; s < e.engine_speeds_rad_s.size(); ++s)
        for (FrictionCorner f : corners) {
          EnvelopePoint p;
          p.gear = c.gear.number;
          p.previous_gear = shift.previous_gear;
          p.upshift = shift.upshift;
          p.start = shift.upshift ? e.upshift_start : e.downshift_start;
          p.engine_speed_rad_s = e.engine_speeds_rad_s[s];
          p.oil_temperature_k = e.oil_temperatures_k[t];
          p.friction = f;
          p.weight = shift.weight * temperature_weights[t] * speed_weights[s];
          p.cold = e.cold_below_k && p.oil_temperature_k < *e.cold_below_k;
          p.time_limit_s = p.cold ? e.cold_time_limit_s.value() : e.time_limit_s.value_or(c.solver.max_time_s);
          points.push_back(p);
        }
  }
  // Checked after the product is formed (envelope_problem), so the total is positive here; each
  // friction corner counts as its own point.
  const double total = std::accumulate(points.begin(), points.end(), 0.0, [](double a, const EnvelopePoint& p) { return a + p.weight; });
  if (!(total > 0) || !std::isfinite(total))
    throw std::logic_error("envelope weights of gear " + std::to_string(c.gear.number) + " sum to " + std::to_string(total));
  for (EnvelopePoint& p : points) p.weight /= total;
  return points;
}

model::Case shift_at(const model::Case& design, const EnvelopePoint& p) {
  model::Case c = constraints::at_operating_point(design, p.engine_speed_rad_s, p.oil_temperature_k);
  if (p.previous_gear != c.operating.previous_gear) {
    c.operating.previous_gear = p.previous_gear;
    c.operating.initial_slip_rad_s.reset(); // from the new shift's idle equilibrium
  }
  c.sleeve.start_travel_m = p.start.travel_m;
  return c;
}

model::Case case_at(const model::Case& design, const EnvelopePoint& p) {
  model::Case c = shift_at(design, p);
  const double scatter = c.requirements.friction_scatter;
  const double factor = p.friction == FrictionCorner::Low ? 1.0 - scatter : p.friction == FrictionCorner::High ? 1.0 + scatter : 1.0;
  c.cone.friction_dynamic *= factor;
  c.cone.friction_static *= factor;
  c.chamfer.friction *= factor;
  return c;
}

} // namespace syncopt::design
