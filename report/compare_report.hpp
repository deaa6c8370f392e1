#pragma once
// `check --compare`'s result as people read it (a table of margins per gear and the keys that
// differ) and as scripts read it (compare.json), both from commands::CompareResult.

#include <string>

#include <nlohmann/json.hpp>

#include "syncopt/commands/compare.hpp"

namespace syncopt::report {

/// {a, b, gears: [{gear, a: {feasible, engagement_time_s}, b: {...}, constraints, changed}]}
/// (the caller adds the provenance of each side).
nlohmann::json compare_json(const commands::CompareResult& r);

std::string compare_text(const commands::CompareResult& r);

} // namespace syncopt::report
