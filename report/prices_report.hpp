#pragma once
// `prices`'s result as people read it (per gear, each limit's step and what it costs) and as
// scripts read it (prices.json), both from commands::PricesResult.

#include <string>

#include <nlohmann/json.hpp>

#include "syncopt/commands/prices.hpp"

namespace syncopt::report {

/// One gear's prices: {gear, objective, feasible, case_objective_s, optimum, optimum_s, prices} or
/// its least_violation.
nlohmann::json prices_json(const design::GearPrices& g);
std::string prices_text(const design::GearPrices& g);

/// {case, objective, gears} (the caller adds the provenance).
nlohmann::json prices_json(const commands::PricesResult& r);
std::string prices_text(const commands::PricesResult& r);

} // namespace syncopt::report
