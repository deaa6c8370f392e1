#pragma once
// `case apply`'s result as JSON: what `--json` prints and Python's case_apply() returns.

#include <nlohmann/json.hpp>

#include "syncopt/commands/case_apply.hpp"

namespace syncopt::report {

/// {"source", "written" (null: a preview), "changes": [{"set", "table", "key", "value", "was",
/// "origin" (null: the file set the key)}], "diff"}.
nlohmann::json case_apply_json(const commands::CaseApplyResult& r);

} // namespace syncopt::report
