#pragma once
// The gears a command runs over: one gear of the case, or every gear.

#include <optional>
#include <vector>

#include "syncopt/cases/case_loader.hpp"

namespace syncopt::commands {

/// `gear` nothing: every gear of the case, in its order; else that gear (the case's error when it
/// has no such gear).
std::vector<const model::Case*> gears_of(const cases::CaseSet& set, std::optional<int> gear);

} // namespace syncopt::commands
