#pragma once
// The feasibility report of `syncopt check --out`: report.md for reading and diffing, and a
// self-contained report.html (inline SVG figures, no network): margin tables coloured by
// margin, each gear's drag map with T_C,max, T_B,max and T_I,max across it, the dimensionless
// maps with the design point, each gear's engagement trace and its sensitivities.

#include <string>
#include <vector>

#include "cases/case_loader.hpp"
#include "constraints/assessment.hpp"
#include "design/sensitivity.hpp"

namespace syncopt::report {

struct GearReport {
  std::string markdown;
  std::string html;
};

/// `sensitivities`: one per gear, in the same order (a section per gear).
GearReport gear_report(const cases::CaseSet& set, const std::vector<constraints::GearAssessment>& gears,
                       const std::vector<design::GearSensitivity>& sensitivities);

} // namespace syncopt::report
