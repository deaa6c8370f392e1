#pragma once
// `whatif`'s result as people read it (the table per gear, each failing temperature's fixes and
// drag relief) and as scripts read it (whatif.json), both from commands::WhatifResult.

#include <string>

#include <nlohmann/json.hpp>

#include "syncopt/commands/whatif.hpp"

namespace syncopt::report {

/// {case, temperatures_c, gears: [...]} (the caller adds the provenance).
nlohmann::json whatif_json(const commands::WhatifResult& r);

std::string whatif_text(const commands::WhatifResult& r);

} // namespace syncopt::report
