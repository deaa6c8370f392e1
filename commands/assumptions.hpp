#pragma once
// `assumptions`: which of the case's assumed values can change a selected gear's verdict within a
// plausible range (design::screen_assumptions), ranked: the ones to measure first.

#include <optional>
#include <string>
#include <vector>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/commands/run_control.hpp"
#include "syncopt/design/assumption_screen.hpp"

namespace syncopt::commands {

inline constexpr double kMinRangePct = 0.1, kMaxRangePct = 90;

struct AssumptionsOptions {
  std::optional<int> gear;                     ///< nothing: every gear
  double range_pct = 20;                       ///< +- of each assumed value where no range gives one: kMinRangePct to kMaxRangePct [%]
  std::vector<design::AssumptionRange> ranges; ///< given ranges, by key as the case file writes it: finite, low below high
  int alignments = 8;                          ///< of the design shift in the linear screen: 1 to design::kMaxAlignments

  std::optional<OptionsError> problem() const;
  bool IsValid(std::string* why) const;
};

struct AssumptionsResult {
  std::string source;
  double relative_range = 0.2; ///< range_pct as a fraction
  design::AssumptionScreen screen;
};

/// `source` resolved with `sets` is the case screened; `case_path` the file whose markings say
/// which values are assumed (cases::assumed_values_of_file). run.progress counts evaluations (the
/// total grows by the ends re-checked). Throws OptionsError, cases::CaseError for a range outside
/// its key's accepted range or a key that is not assumed, parallel::Cancelled on run.cancel.
AssumptionsResult assumptions(const cases::CaseSource& source, const std::vector<std::string>& sets, const std::string& case_path,
                              const AssumptionsOptions& options, const RunControl& run = {});

} // namespace syncopt::commands
