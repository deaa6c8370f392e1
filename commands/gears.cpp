#include "syncopt/commands/gears.hpp"

namespace syncopt::commands {

std::vector<const model::Case*> gears_of(const cases::CaseSet& set, std::optional<int> gear) {
  std::vector<const model::Case*> out;
  if (gear) out.push_back(&set.gear(*gear));
  else
    for (const model::Case& c : set.gears) out.push_back(&c);
  return out;
}

} // namespace syncopt::commands
