#include "syncopt/model/envelope_weights.hpp"

#include <cfloat>
#include <numeric>
#include <sstream>

#include "syncopt/model/drag_map.hpp"

namespace syncopt::model {

std::vector<EnvelopeShift> envelope_shifts(const Case& c) {
  const OperatingEnvelope& e = c.envelope;
  std::vector<EnvelopeShift> out;
  for (int previous : previous_gears(c.transmission, c.gear.number)) {
    const bool up = previous < c.gear.number;
    if ((up && e.shifts == ShiftSelection::Down) || (!up && e.shifts == ShiftSelection::Up)) continue;
    const double share = e.shifts == ShiftSelection::Both ? (up ? e.upshift_weight : 1.0 - e.upshift_weight) : 1.0;
    out.push_back({previous, up, share});
  }
  return out;
}

std::vector<double> normalised_weights(const std::vector<double>& weights, std::size_t count) {
  if (weights.empty()) return std::vector<double>(count, count ? 1.0 / static_cast<double>(count) : 0.0);
  const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
  std::vector<double> out(weights);
  for (double& w : out) w = total > 0 ? w / total : 0.0;
  return out;
}

std::size_t envelope_corner_count(const Case& c) {
  switch (c.envelope.friction) {
    case FrictionSelection::Nominal: return 1;
    case FrictionSelection::Ends: return 2;
    case FrictionSelection::All: return 3;
  }
  return 1;
}

std::optional<EnvelopeProblem> envelope_problem(const Case& c) {
  const OperatingEnvelope& e = c.envelope;
  if (e.empty() || e.oil_temperatures_k.empty()) return std::nullopt; // none, or reported as missing
  const int gear = c.gear.number;
  const std::vector<int> possible = previous_gears(c.transmission, gear);
  const std::vector<EnvelopeShift> shifts = envelope_shifts(c);
  std::ostringstream os;
  if (shifts.empty()) {
    os << "envelope.shifts = \"" << (e.shifts == ShiftSelection::Up ? "up" : "down") << "\": gear " << gear << " has no "
       << (e.shifts == ShiftSelection::Up ? "upshift" : "downshift") << " into it (the DCT shifts into it only from gear";
    for (int p : possible) os << " " << p;
    os << "); accepted: a direction the gear has, or \"both\"";
    return EnvelopeProblem{"envelope.shifts", os.str()};
  }
  double shift_total = 0;
  for (const EnvelopeShift& s : shifts) shift_total += s.weight;
  if (!(shift_total > 0)) {
    os << "envelope.upshift_weight = " << e.upshift_weight << " gives every envelope point weight 0: the only shift into gear "
       << gear << " is the " << (shifts.front().upshift ? "upshift" : "downshift") << " from gear " << shifts.front().previous_gear
       << ", and its share is " << shifts.front().weight << "; accepted: a weight that leaves that shift a positive share, or "
       << "envelope.shifts = \"" << (shifts.front().upshift ? "up" : "down") << "\"";
    return EnvelopeProblem{"envelope.upshift_weight", os.str()};
  }
  const std::size_t points = shifts.size() * e.oil_temperatures_k.size() * e.engine_speeds_rad_s.size() * envelope_corner_count(c);
  if (points > kMaxEnvelopePoints) {
    os << shifts.size() << " shift(s) x " << e.oil_temperatures_k.size() << " temperature(s) x " << e.engine_speeds_rad_s.size()
       << " speed(s) x " << envelope_corner_count(c) << " friction corner(s) = " << points << " envelope points; accepted at most "
       << kMaxEnvelopePoints;
    return EnvelopeProblem{"envelope.engine_speeds_rpm", os.str()};
  }
  if (points * static_cast<std::size_t>(e.alignments) > kMaxEnvelopeEngagements) {
    os << points << " envelope points x " << e.alignments << " alignments = " << points * static_cast<std::size_t>(e.alignments)
       << " engagements per design evaluation; accepted at most " << kMaxEnvelopeEngagements;
    return EnvelopeProblem{"envelope.alignments", os.str()};
  }
  // The product per point, after it is formed: a product of positive shares that underflows
  // would silently drop the point.
  const std::vector<double> wt = normalised_weights(e.temperature_weights, e.oil_temperatures_k.size());
  const std::vector<double> ws = normalised_weights(e.speed_weights, e.engine_speeds_rad_s.size());
  for (const EnvelopeShift& s : shifts)
    for (std::size_t t = 0; t < wt.size(); ++t)
      for (std::size_t k = 0; k < ws.size(); ++k) {
        const double product = s.weight * wt[t] * ws[k];
        if (s.weight > 0 && wt[t] > 0 && ws[k] > 0 && product < DBL_MIN) {
          os << "the envelope point (shift from gear " << s.previous_gear << ", temperature " << t + 1 << ", speed " << k + 1
             << ") has positive weights on every axis (" << s.weight << " x " << wt[t] << " x " << ws[k]
             << ") whose product underflows to " << product << "; accepted: weights within a factor 1e100 of the largest on each axis";
          return EnvelopeProblem{"envelope.speed_weights", os.str()};
        }
      }
  return std::nullopt;
}

} // namespace syncopt::model
