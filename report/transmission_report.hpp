#pragma once
// `check --transmission`'s result rendered: the JSON (one writer) and the text (the matrix side x
// temperature, the cycle-weighted mean, the worst shift, each synchroniser's verdict).

#include <string>

#include <nlohmann/json.hpp>

#include "syncopt/commands/transmission_check.hpp"
#include "syncopt/commands/transmission_optimum.hpp"

namespace syncopt::report {

nlohmann::json transmission_json(const commands::TransmissionCheckResult& r);
std::string transmission_text(const commands::TransmissionCheckResult& r);

/// optimise --transmission: per side alone and joint, the lower bound, the cost of sharing,
/// the back ends' agreement and what the structure saved.
nlohmann::json transmission_optimum_json(const commands::TransmissionOptimum& r);
std::string transmission_optimum_text(const commands::TransmissionOptimum& r);

} // namespace syncopt::report
