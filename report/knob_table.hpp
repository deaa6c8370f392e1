#pragma once
// The cold-start knob table (design/drag_knobs.hpp) in the words of check's text, its JSON and
// the report.

#include <string>

#include <nlohmann/json.hpp>

#include "syncopt/design/drag_knobs.hpp"

namespace syncopt::report {

/// "clutch1.open_flow_l_min 1 to 0.5 L/min" (every change of a row, "; " between).
std::string knob_changes_text(const design::KnobEffect& e);
/// "passes" or "still fails: sync_capacity, block_out".
std::string knob_verdict_text(const design::KnobEffect& e);
/// "--set clutch2.clearance_mm=0.3 ...": a row's changes as the user applies them.
std::string knob_set_words(const design::KnobEffect& e);
/// The table as check prints it under a gear's fixes, a restoring row with the `case apply` line
/// that writes it into `source`; empty without rows.
std::string knob_table_text(const design::KnobTable& t, const std::string& source);
nlohmann::json knob_table_json(const design::KnobTable& t);

} // namespace syncopt::report
