#pragma once
// `assumptions`'s result as people read it (the values that can change a verdict, those close to
// it, the rest) and as scripts read it (assumptions.json), both from commands::AssumptionsResult.

#include <string>

#include <nlohmann/json.hpp>

#include "syncopt/commands/assumptions.hpp"

namespace syncopt::report {

/// {assumptions: [...], skipped, check_reruns}.
nlohmann::json screen_json(const design::AssumptionScreen& s);
std::string screen_text(const design::AssumptionScreen& s, const std::string& source, double relative_range);

/// {case, relative_range, assumptions, skipped, check_reruns} (the caller adds the provenance).
nlohmann::json assumptions_json(const commands::AssumptionsResult& r);
std::string assumptions_text(const commands::AssumptionsResult& r);

} // namespace syncopt::report
