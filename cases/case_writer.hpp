#pragma once
// Writes a resolved case back out in file units: as JSON (`case check --json`) and as a
// loadable TOML case (optimised designs). Both walk the schema, so they cover every key.

#include <string>

#include <nlohmann/json.hpp>

#include "syncopt/cases/case_loader.hpp"

namespace syncopt::cases {

/// One gear's case: {"section": {"key_unit": value, ...}, ..., "derived": {...}}; absent optional keys are null.
nlohmann::json case_to_json(const model::Case& c);

/// The whole file: {"source", "name", "default_gear", "gears": [...]}.
nlohmann::json case_set_to_json(const CaseSet& set);

/// A single-gear case file that loads back to the same Case.
std::string case_to_toml(const model::Case& c);

/// Human-readable listing with units, one key a line.
std::string case_to_text(const model::Case& c);

} // namespace syncopt::cases
