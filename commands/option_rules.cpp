#include "syncopt/commands/option_rules.hpp"

#include "syncopt/cases/number_text.hpp"
#include "syncopt/common/text.hpp"
#include "syncopt/design/gear_optimum.hpp"

namespace syncopt::commands {

std::optional<OptionsError> oil_temperatures_problem(const std::string& field, const std::vector<double>& temps_c) {
  if (temps_c.empty()) return std::nullopt;
  // As text, so that the list's rule and words are those of every list of numbers.
  std::string text;
  for (double t : temps_c) text += (text.empty() ? "" : ",") + common::shortest_number(t);
  if (std::string why = cases::check_number_list("", text, cases::kOilTemperatures, nullptr); !why.empty()) return OptionsError(field, why);
  return std::nullopt;
}

std::optional<OptionsError> whole_number_problem(const std::string& field, long long value, long long low, long long high) {
  if (value >= low && value <= high) return std::nullopt;
  return OptionsError(field, std::to_string(value) + " is outside [" + std::to_string(low) + ", " + std::to_string(high) + "]");
}

std::optional<OptionsError> alignments_problem(int alignments) { return whole_number_problem("alignments", alignments, 1, design::kMaxAlignments); }

std::optional<OptionsError> evaluations_problem(int max_evaluations) {
  return whole_number_problem("max_evaluations", max_evaluations, design::kMinEvaluations, design::kMaxEvaluations);
}

std::optional<OptionsError> alignment_problem(const std::string& field, const std::optional<double>& alignment_rad) {
  if (!alignment_rad) return std::nullopt;
  if (std::string why = cases::check_number("", common::shortest_number(*alignment_rad), cases::kAlignment, nullptr); !why.empty())
    return OptionsError(field, why);
  return std::nullopt;
}

} // namespace syncopt::commands
