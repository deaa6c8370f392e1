#pragma once
// `simulate`: one engagement of one gear at the case's operating point.

#include <optional>
#include <string>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/commands/run_control.hpp"
#include "syncopt/model/engagement.hpp"

namespace syncopt::commands {

struct SimulateOptions {
  std::optional<int> gear;             ///< nothing: the case's default gear
  std::optional<double> alignment_rad; ///< psi_0 at the start of the second free travel, in cases::kAlignment; nothing: the case's
  bool record_trace = false;           ///< keep the sampled trace (the figures', the CSV's)

  std::optional<OptionsError> problem() const;
  bool IsValid(std::string* why) const;
};

struct SimulateResult {
  std::string source;
  const model::Case* gear = nullptr; ///< into the case set it was computed from
  model::EngagementResult result;
};

SimulateResult simulate(const cases::CaseSet& set, const SimulateOptions& options, const RunControl& run = {});

} // namespace syncopt::commands
