#pragma once
// A gear's whole assessment: its drag map, its simulated shifts and every constraint, with a
// verdict. This is what `syncopt check`, `whatif` and the optimiser's re-check read.

#include <optional>
#include <string>
#include <vector>

#include "syncopt/constraints/alignment_bands.hpp"
#include "syncopt/constraints/closed_form.hpp"
#include "syncopt/constraints/thermal.hpp"
#include "syncopt/model/drag_map.hpp"

namespace syncopt::constraints {

/// The design shift at one tooth alignment psi_0 (model.md 5.2).
struct AlignmentRun {
  std::string what;          ///< "pitch 3/8", "tip on tip", "flank next to the tip (+)", ...
  double alignment_rad = 0;  ///< psi_0
  model::EngagementResult result;
};

/// The design shift over the alignments a shift can meet: `constraints.check_alignments` evenly
/// over one pitch (the sample an engaged fraction is read from), the extremes (tip on tip, a
/// flank just beside the tip land on either side), and the bands of failing alignments over the
/// pitch (`constraints.alignment_scan`, edges bisected; a failing run outside them adds its own).
/// The verdict needs the failing share of the pitch within `constraints.max_failing_alignments_pct`.
struct AlignmentCoverage {
  std::vector<AlignmentRun> runs; ///< the pitch sample first, then the extremes
  int pitch_samples = 0;
  AlignmentBands bands;
  double allowed_failing_fraction = 0;
  int engaged() const;
  int pitch_engaged() const;      ///< of the pitch sample
  bool all_engaged() const { return engaged() == static_cast<int>(runs.size()); }
  bool acceptable() const { return bands.failing_fraction() <= allowed_failing_fraction; }
  /// The mean engagement time over the pitch sample, where every one of them engaged: the same
  /// quadrature as the optimiser's design objective, so the same number as `prices`,
  /// `sensitivity` and `optimise`'s baseline for the same design.
  std::optional<double> mean_time_s() const;
};

/// One tooth pitch 2 pi / z of the gear's chamfers.
double tooth_pitch_rad(const model::Case& c);

/// Alignment k of n spread evenly over one tooth pitch, psi_0 = (k + 1/2) 2 pi / (z n): the one
/// quadrature of `check`, the optimiser's objectives and their re-check.
double pitch_alignment_rad(const model::Case& c, int k, int n);

/// The design shift `c` (at its operating point) over the alignments of AlignmentCoverage.
AlignmentCoverage alignment_coverage(const model::Case& c);

struct GearAssessment {
  model::Case design;
  std::vector<model::DragMapPoint> map;
  std::vector<ShiftEvidence> shifts; ///< [0]: the design shift
  std::vector<ConstraintResult> constraints;
  AlignmentCoverage alignments;       ///< the design shift over the tooth alignments
  bool feasible = false;              ///< every constraint satisfied, the design shift engaged at every alignment
  std::optional<double> engagement_time_s; ///< of the design shift at the case's alignment (operating.alignment, else mid-gap), if it engaged
  std::optional<double> mean_engagement_time_s() const { return alignments.mean_time_s(); } ///< over the pitch sample
};

/// What an assessment's verdict covers, in words, for every output to print beside it: "design
/// shift 5-4 (2000 rpm, 40 degC) over 8 alignments of the pitch and the tip/flank extremes (bands
/// from a scan of 240); severe shift 5-4 (4000 rpm, 40 degC); drag map: 80 points, 2 shifts at
/// 40, -20 degC".
std::string scope_text(const GearAssessment& a);

/// "5-4": the shift of a case (its previous gear, then its gear).
std::string shift_name(const model::Case& shift);

/// A simulated shift as a constraint weighs it: what it is, where it ran (the case's previous
/// gear, engine speed and oil) and its result.
ShiftEvidence evidence_of(std::string what, const model::Case& shift, model::EngagementResult result);

/// The verdict of an assessment, derived one way wherever one is made: its design shift (shifts[0])
/// engaged, at every alignment of its coverage, and every constraint satisfied.
bool verdict_of(const GearAssessment& a);

/// Every constraint of the registry (constraints/registry.hpp) from a map and simulated shifts.
std::vector<ConstraintResult> evaluate_constraints(const model::Case& c, const std::vector<model::DragMapPoint>& map,
                                                   const std::vector<ShiftEvidence>& shifts);

/// The case's shift at another engine speed and oil temperature: it starts from that shift's idle
/// equilibrium (a constant-drag case keeps its given initial slip).
model::Case at_operating_point(const model::Case& c, double engine_rad_s, double oil_temperature_k);

/// The design shift (and the case's severe shift) at one oil temperature, simulated.
std::vector<ShiftEvidence> simulate_design_shifts(const model::Case& c, double oil_temperature_k);

/// The gear's case judged over the drag map at `oil_temperatures_k` (empty: the case's own
/// constraints.oil_temps_c): the one scope that a check's verdict, its fixes and its report's
/// windows and sensitivities all read, so that none of them judges other temperatures.
model::Case over_drag_map_temperatures(const model::Case& c, const std::vector<double>& oil_temperatures_k);

/// Builds the gear's drag map over `oil_temperatures_k` (empty: the case's), simulates its design
/// shifts at the case's oil temperature, and evaluates every constraint.
GearAssessment assess_gear(const model::Case& c, const std::vector<double>& oil_temperatures_k = {});

/// The same with a drag map already built (it does not depend on the design), the design shifts
/// simulated at `oil_temperature_k`: what a study that varies the design calls.
GearAssessment assess_design(const model::Case& c, std::vector<model::DragMapPoint> map, double oil_temperature_k);

} // namespace syncopt::constraints
