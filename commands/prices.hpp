#pragma once
// `prices`: what each limit costs at each selected gear's optimum (design::gear_prices): each
// active condition, each bound the optimum sits on, each candidate change beyond the geometry;
// where no design in the bounds is feasible, what stays violated at the least violation.

#include <optional>
#include <string>
#include <vector>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/commands/run_control.hpp"
#include "syncopt/design/prices.hpp"

namespace syncopt::commands {

struct PricesOptions {
  std::optional<int> gear;                                 ///< nothing: every gear
  design::Objective objective = design::Objective::Design; ///< design or mean (a worst case has no multipliers to price)
  int alignments = 8;                                      ///< of the design objective: 1 to design::kMaxAlignments
  int max_evaluations = 300;                               ///< per solve: design::kMinEvaluations to design::kMaxEvaluations

  std::optional<OptionsError> problem() const;
  bool IsValid(std::string* why) const;
};

struct PricesResult {
  std::string source;
  design::Objective objective = design::Objective::Design;
  std::vector<design::GearPrices> gears; ///< in the case's order
};

/// One gear after another (Ipopt's solves take one lock; run.threads go to each solve's
/// differences); run.progress counts the gears; run.cancel is looked at between gears.
PricesResult prices(const cases::CaseSet& set, const PricesOptions& options, const RunControl& run = {});

} // namespace syncopt::commands
