#pragma once
// The `--set` words that write a command's answer into its case: `case apply --from RESULT.json`
// reads check's fix, optimise's optimum or calibrate's fitted values from the JSON the command
// printed (or wrote into --out), so the answer reaches the file at the precision it was printed.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "syncopt/cases/case_loader.hpp"

namespace syncopt::commands {

/// Which answer to take where a result holds several. check: "nearest" (each failing gear's
/// nearest feasible fix), "all" (all variables free) or a design variable's name alone
/// ("chamfer_angle_deg"); optimise: "best" (each gear's faster re-checked optimum, on the
/// manufacturing grid where that passes, as its optimised_*.toml) or "exact" (unrounded);
/// calibrate: "fit" (every fitted value). Empty: the first of each.
struct AnswerPick {
  std::string which;
};

/// The answer as --set words for `set` (a shared key under its synchroniser, a gear's under
/// gears.N.). Throws OptionsError ("from") for a JSON that is no such result or holds no answer
/// (a feasible check, an infeasible optimum, a fit that is not an estimate), ("pick") for a pick
/// the result has no answer for.
std::vector<std::string> answer_sets(const nlohmann::json& result, const cases::CaseSet& set, const AnswerPick& pick);

} // namespace syncopt::commands
