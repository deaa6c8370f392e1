#pragma once
// The rules that options of several commands share, in the library's words.

#include <optional>
#include <string>
#include <vector>

#include "syncopt/commands/run_control.hpp"

namespace syncopt::commands {

/// A list of oil temperatures [degC] as `field`: each in cases::kOilTemperatures, each once (0 and
/// -0 are one), at most cases::kMaxListElements; an empty list passes (the caller decides).
std::optional<OptionsError> oil_temperatures_problem(const std::string& field, const std::vector<double>& temps_c);

/// A whole number as `field` in [low, high]: "9 is outside [10, 100000]".
std::optional<OptionsError> whole_number_problem(const std::string& field, long long value, long long low, long long high);

/// The tooth alignments of the design objective: 1 to design::kMaxAlignments.
std::optional<OptionsError> alignments_problem(int alignments);

/// A solve's evaluations: design::kMinEvaluations to design::kMaxEvaluations.
std::optional<OptionsError> evaluations_problem(int max_evaluations);

/// A fixed tooth alignment psi_0 [rad] as `field`: finite, in cases::kAlignment; nothing passes.
std::optional<OptionsError> alignment_problem(const std::string& field, const std::optional<double>& alignment_rad);

} // namespace syncopt::commands
