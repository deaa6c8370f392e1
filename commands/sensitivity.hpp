#pragma once
// `sensitivity`: for each selected gear's design, the derivative and elasticity of the objective
// and of every margin with respect to the design variables and the uncertain parameters
// (design::sensitivity), ranked; gears in parallel.

#include <optional>
#include <string>
#include <vector>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/commands/run_control.hpp"
#include "syncopt/design/sensitivity.hpp"

namespace syncopt::commands {

struct SensitivityOptions {
  std::optional<int> gear;                            ///< nothing: every gear
  design::Objective objective = design::Objective::Design;
  int alignments = 8;                                 ///< of the design objective: 1 to design::kMaxAlignments
  double relative_step = 1e-3;                        ///< of each value: 1e-6 to 0.05

  std::optional<OptionsError> problem() const;
  bool IsValid(std::string* why) const;
};

struct SensitivityResult {
  std::string source;
  SensitivityOptions options;                 ///< as run
  std::vector<design::GearSensitivity> gears; ///< in the case's order
};

SensitivityResult sensitivity(const cases::CaseSet& set, const SensitivityOptions& options, const RunControl& run = {});

} // namespace syncopt::commands
