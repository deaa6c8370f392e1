#pragma once
// `check`'s result as scripts read it (check.json and --json): from commands::CheckResult.

#include <nlohmann/json.hpp>

#include "syncopt/commands/check.hpp"

namespace syncopt::report {

/// {case, feasible, gears: [...]} (the caller adds the provenance).
nlohmann::json check_json(const commands::CheckResult& r);

} // namespace syncopt::report
