#include "syncopt/constraints/alignment_bands.hpp"

#include <algorithm>
#include <array>

namespace syncopt::constraints {
namespace {
// Edges to 1e-7 of the distance bracketed: far below the optimisers' finite-difference steps
// (1e-3 of a variable's span) and the integrator's own noise on an edge.
constexpr double kEdgeTolerance = 1e-7;

bool engages(model::EngagementSimulator& sim, const model::EngagementSimulator::Prefix& prefix, double psi) {
  return sim.finish(prefix, psi).outcome == model::Outcome::Engaged;
}

struct Edge {
  double at_rad;     ///< midway between the last failing and the first engaging alignment
  double engaging_rad;
};

// The edge between a failing alignment and an engaging one.
Edge edge(model::EngagementSimulator& sim, const model::EngagementSimulator::Prefix& prefix, double failing, double engaging) {
  const double tolerance = kEdgeTolerance * std::abs(engaging - failing);
  while (std::abs(engaging - failing) > tolerance) {
    const double mid = 0.5 * (failing + engaging);
    (engages(sim, prefix, mid) ? engaging : failing) = mid;
  }
  return {0.5 * (failing + engaging), engaging};
}
} // namespace

std::optional<double> AlignmentBand::time_inside_s(double alignment_rad) const {
  if (time_before_s && time_after_s) {
    const double w = std::clamp((alignment_rad - from_rad) / std::max(width_rad(), 1e-300), 0.0, 1.0);
    return *time_before_s + w * (*time_after_s - *time_before_s);
  }
  return time_before_s ? time_before_s : time_after_s;
}

double AlignmentBands::failing_fraction() const {
  double width = 0;
  for (const AlignmentBand& b : bands) width += b.width_rad();
  return pitch_rad > 0 ? std::min(width / pitch_rad, 1.0) : 0.0;
}

AlignmentBand band_around(model::EngagementSimulator& sim, const model::EngagementSimulator::Prefix& prefix, double alignment_rad,
                          model::Outcome outcome, double reach_rad) {
  AlignmentBand band{alignment_rad - reach_rad, alignment_rad + reach_rad, outcome, std::nullopt, std::nullopt};
  // Outwards on each side at doubling distances; the first that engages brackets the edge.
  for (const double side : {-1.0, 1.0}) {
    double failing = alignment_rad;
    for (const double fraction : std::array{1.0 / 64, 1.0 / 16, 1.0 / 4, 1.0}) {
      const double probe = alignment_rad + side * fraction * reach_rad;
      if (!engages(sim, prefix, probe)) {
        failing = probe;
        continue;
      }
      const Edge e = edge(sim, prefix, failing, probe);
      (side < 0 ? band.from_rad : band.to_rad) = e.at_rad;
      (side < 0 ? band.time_before_s : band.time_after_s) = sim.finish(prefix, e.engaging_rad).total_time_s;
      break;
    }
  }
  return band;
}

AlignmentBands failing_bands(model::EngagementSimulator& sim, const model::EngagementSimulator::Prefix& prefix, double pitch_rad,
                             int scan) {
  AlignmentBands out;
  out.pitch_rad = pitch_rad;
  out.scanned = scan;
  std::vector<model::EngagementResult> runs;
  const auto at = [&](int k) { return (k + 0.5) * pitch_rad / scan; };
  for (int k = 0; k < scan; ++k) runs.push_back(sim.finish(prefix, at(k)));
  const auto fails = [&](int k) { return runs[static_cast<std::size_t>((k % scan + scan) % scan)].outcome != model::Outcome::Engaged; };
  int first_engaged = 0;
  while (first_engaged < scan && fails(first_engaged)) ++first_engaged;
  if (first_engaged == scan) { // every alignment fails (a failure before the teeth meet, or everywhere at them)
    out.bands.push_back({0, pitch_rad, runs.front().outcome, std::nullopt, std::nullopt});
    return out;
  }
  // Walk one pitch from an engaging alignment, so a band across the pitch's end stays whole.
  for (int k = first_engaged + 1; k <= first_engaged + scan; ++k) {
    if (!fails(k)) continue;
    int last = k;
    while (fails(last + 1)) ++last;
    AlignmentBand b;
    b.outcome = runs[static_cast<std::size_t>(k % scan)].outcome;
    b.from_rad = edge(sim, prefix, at(k), at(k - 1)).at_rad;
    b.to_rad = edge(sim, prefix, at(last), at(last + 1)).at_rad;
    out.bands.push_back(b);
    k = last;
  }
  std::sort(out.bands.begin(), out.bands.end(), [](const AlignmentBand& a, const AlignmentBand& b) { return a.from_rad < b.from_rad; });
  return out;
}

} // namespace syncopt::constraints
