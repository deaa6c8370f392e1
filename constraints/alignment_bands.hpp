#pragma once
// The tooth alignments at which a shift fails, as bands of the pitch (issue 22, item 3; model.md
// (M28)). A sleeve that meets the gear a little beside the tip land can be pushed back onto the land and
// stall there: on dct6 that happens in a band of 0.5-0.8 % of the pitch for every geometry in
// the bounds, about three tip-land widths wide (docs/decisions.md, "Constraints"). A sample of
// alignments hits such a band by chance; its measured width is the chance that a shift meets it.
// Edges are found by bisection over the alignment from the same phases 0-4, so the failing
// fraction varies continuously with the design.

#include <optional>
#include <string>
#include <vector>

#include "syncopt/model/engagement.hpp"

namespace syncopt::constraints {

struct AlignmentBand {
  double from_rad = 0, to_rad = 0; ///< psi_0 at its edges (to > from; may extend past one pitch)
  model::Outcome outcome = model::Outcome::Engaged; ///< of the alignment that found it
  /// The engagement times just outside each edge (band_around; absent where the band was cut at
  /// its reach): what a sample inside the band is given, interpolated, so that an objective
  /// over samples stays continuous while a narrow band crosses one.
  std::optional<double> time_before_s, time_after_s;
  double width_rad() const { return to_rad - from_rad; }
  /// The time at `alignment_rad` inside the band, interpolated between the times outside its
  /// edges (the one there is where one is missing); absent when neither is known.
  std::optional<double> time_inside_s(double alignment_rad) const;
};

struct AlignmentBands {
  double pitch_rad = 0;
  int scanned = 0;                  ///< alignments simulated evenly over the pitch
  std::vector<AlignmentBand> bands; ///< disjoint, in order of from_rad
  double failing_fraction() const;  ///< of the pitch
};

/// The band of failing alignments around `alignment_rad` (a failing one), each edge within
/// `reach_rad` of it (a band reaching that far is cut there); edges to 1e-7 of the reach.
AlignmentBand band_around(model::EngagementSimulator& sim, const model::EngagementSimulator::Prefix& prefix, double alignment_rad,
                          model::Outcome outcome, double reach_rad);

/// The failing bands over one pitch from `scan` evenly spaced alignments, each failing run of
/// them bracketed by its engaging neighbours and its edges bisected. A band narrower than the
/// spacing can fall between two alignments: the resolution is pitch / scan.
AlignmentBands failing_bands(model::EngagementSimulator& sim, const model::EngagementSimulator::Prefix& prefix, double pitch_rad,
                             int scan);

} // namespace syncopt::constraints
