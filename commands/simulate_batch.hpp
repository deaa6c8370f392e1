#pragma once
// A batch of engagements: many variants of one case (each a list of overrides after the base's),
// each simulated at its gear's operating point, in the variants' order for any thread count.

#include <optional>
#include <string>
#include <vector>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/commands/run_control.hpp"
#include "syncopt/commands/variant_error.hpp"
#include "syncopt/model/engagement.hpp"

namespace syncopt::commands {

inline constexpr std::size_t kMaxBatchVariants = 1000000; ///< the memory of a batch is bounded by its count

struct BatchOptions {
  std::optional<int> gear;                        ///< nothing: each variant's default gear
  std::vector<std::vector<std::string>> variants; ///< each variant's overrides (`key=value`), after the base's: at most kMaxBatchVariants

  std::optional<OptionsError> problem() const;
  bool IsValid(std::string* why) const;
};

struct BatchItem {
  cases::CaseSet set;             ///< the variant resolved
  model::EngagementResult result; ///< of set.gear(gear)
  int gear = 0;
};

/// Every variant resolved first (the first the case refuses, in order, is thrown as VariantError
/// with its index; nothing is simulated), then simulated; run.progress counts the variants
/// simulated; parallel::Cancelled once run.cancel is set.
std::vector<BatchItem> simulate_batch(const cases::CaseSource& source, const std::vector<std::string>& sets, const BatchOptions& options,
                                      const RunControl& run = {});

} // namespace syncopt::commands
