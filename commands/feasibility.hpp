#pragma once
// What `check --out`'s feasibility report shows beyond the check itself: per checked gear its
// sensitivities and its design window, and the values the case file marks as assumed. The report
// renders this with the check's result; it computes nothing of its own.

#include <vector>

#include "syncopt/cases/assumptions.hpp"
#include "syncopt/cases/case_loader.hpp"
#include "syncopt/commands/check.hpp"
#include "syncopt/commands/run_control.hpp"
#include "syncopt/design/sensitivity.hpp"
#include "syncopt/design/window.hpp"

namespace syncopt::commands {

/// The report's design window: the default plane (cone angle x chamfer angle) on a coarser
/// simulated grid than `syncopt window`'s, so that a report costs seconds, not minutes.
inline constexpr int kReportWindowCoarse = 9;
inline constexpr int kReportWindowEvaluations = 200;

struct FeasibilityEvidence {
  std::vector<design::GearSensitivity> sensitivities; ///< one per checked gear, in the check's order
  std::vector<design::DesignWindow> windows;          ///< one per checked gear
  std::vector<cases::AssumedValue> assumed;           ///< the case file's assumed values (its comments)
};

/// Each of `checked`'s gears' sensitivities (the design objective at its check alignments) and
/// design window, on run.threads workers; run.progress counts the 2 x gears items. Throws
/// parallel::Cancelled once run.cancel is set.
FeasibilityEvidence feasibility_evidence(const cases::CaseSet& set, const CheckResult& checked, const RunControl& run = {});

} // namespace syncopt::commands
