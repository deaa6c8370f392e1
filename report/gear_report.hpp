#pragma once
// The feasibility report of `syncopt check --out`: report.md for reading and diffing, and a
// self-contained report.html (inline SVG figures, no network, an A4 print stylesheet): a verdict
// banner (which gear fails, which constraint, at which worst point, its nearest feasible designs
// as --set lines, and what the drag must give), what the drag maps covered with a warning when cold oil was not checked, provenance,
// margin tables, per gear its drag map against its capacity lines, the design charts and the
// engagement of its design shift as numbered, captioned figures (also written as SVG and PNG
// files), its sensitivities, and the inputs with units and the values the case marks as assumed.

#include <string>
#include <vector>

#include "syncopt/cases/assumptions.hpp"
#include "syncopt/cases/case_loader.hpp"
#include "syncopt/commands/check.hpp"
#include "syncopt/commands/feasibility.hpp"
#include "syncopt/commands/transmission_check.hpp"
#include "syncopt/constraints/assessment.hpp"
#include "syncopt/design/nearest_fix.hpp"
#include "syncopt/design/sensitivity.hpp"
#include "syncopt/design/window.hpp"
#include "syncopt/report/gnuplot.hpp"
#include "syncopt/report/provenance.hpp"

namespace syncopt::report {

/// Oil at or below this was "cold" for the coverage warning: cold-start drag is several times the
/// warm drag (docs/decisions.md).
inline constexpr double kColdOilC = 0.0;

struct ReportInputs {
  const cases::CaseSet* set = nullptr;
  std::vector<constraints::GearAssessment> gears;
  std::vector<design::GearSensitivity> sensitivities;          ///< one per gear, or none
  std::vector<std::vector<design::DesignFix>> fixes;          ///< one per gear (design::smallest_fixes); empty for a feasible gear
  std::vector<design::DesignWindow> windows;                  ///< one per gear (design::design_window), or none
  std::vector<design::KnobTable> knobs;                       ///< one per gear where no geometry carries its drag (check's), or none
  Provenance provenance;
  std::vector<cases::AssumedValue> assumed;
  /// check --transmission: its page goes in front of the gear pages (nothing: none).
  const commands::TransmissionCheckResult* transmission = nullptr;
};

struct GearReport {
  std::string markdown;
  std::string html;
  std::vector<Figure> figures; ///< figNN_<what>.svg and .png, numbered as in the report, and the
                               ///< theory manual the report links to (theory_model.md, theory_drag.md)
};

GearReport gear_report(const ReportInputs& in);

/// What a gear's drag-map figure draws, read from the assessment's own map and constraint
/// results so that it shows what was checked: per shift direction and oil temperature the peak
/// opposing drag (sync_capacity's quantity) and the drag at synchronism, |T_D| at dw = 0
/// (indexing's; block_out's s T_D where that opposes unblocking), and the limits they are checked
/// against.
struct DragChart {
  struct Series {
    bool upshift = false;
    double oil_temp_c = 0;
    std::vector<double> engine_rpm, peak_opposing_nm, at_synchronism_nm;
  };
  std::vector<Series> series;
  double sync_limit_nm = 0, block_out_limit_nm = 0, indexing_limit_nm = 0;
};
DragChart drag_chart(const constraints::GearAssessment& a);

/// The feasibility report of `check --out`: the gears' assessments and fixes as `check` found
/// them, with what commands::feasibility_evidence computed for them, rendered by gear_report().
GearReport feasibility_report(const cases::CaseSet& set, const commands::CheckResult& checked, const commands::FeasibilityEvidence& evidence,
                              const commands::TransmissionCheckResult* transmission = nullptr);

/// One line of the failing share of the pitch: its bands (outcome, psi_0 range) against the
/// allowed share, or none at the scan's resolution.
std::string bands_text(const constraints::AlignmentCoverage& c);

} // namespace syncopt::report
