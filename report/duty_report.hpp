#pragma once
// `duty`'s result rendered: the JSON (one writer), the text table, and each engagement as CSV.

#include <string>

#include <nlohmann/json.hpp>

#include "syncopt/commands/duty.hpp"

namespace syncopt::report {

nlohmann::json duty_json(const commands::DutyResult& r);
/// Per gear: its shaft, engagements up and down, each per km, preselections and shifts; then the totals.
std::string duty_text(const commands::DutyResult& r);
/// One row per engagement: time_s, gear, engaged_gear, direction, trigger, vehicle_speed_kmh,
/// engine_speed_rpm, oil_temp_c (empty where the trace has none).
std::string duty_engagements_csv(const commands::DutyResult& r);

} // namespace syncopt::report
