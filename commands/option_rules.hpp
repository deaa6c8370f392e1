#pragma once
// The rules that options of several commands share, in the library's words.

#include <optional>
#include <string>
#include <vector>

#include "commands/run_control.hpp"

namespace syncopt::commands {

/// A list of oil temperatures [degC] as `field`: each in cases::kOilTemperatures, each once (0 and
/// -0 are one), at most cases::kMaxListElements; an empty list passes (the caller decides).
std::optional<OptionsError> oil_temperatures_problem(const std::string& field, const std::vector<double>& temps_c);

/// A fixed tooth alignment psi_0 [rad] as `field`: finite, in cases::kAlignment; nothing passes.
std::optional<OptionsError> alignment_problem(const std::string& field, const std::optional<double>& alignment_rad);

} // namespace syncopt::commands
