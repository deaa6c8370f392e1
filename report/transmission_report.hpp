#pragma once
// `check --transmission`'s result rendered: the JSON (one writer) and the text (the matrix side x
// temperature, the cycle-weighted mean, the worst shift, each synchroniser's verdict).

#include <string>

#include <nlohmann/json.hpp>

#include "syncopt/commands/transmission_check.hpp"

namespace syncopt::report {

nlohmann::json transmission_json(const commands::TransmissionCheckResult& r);
std::string transmission_text(const commands::TransmissionCheckResult& r);

} // namespace syncopt::report
