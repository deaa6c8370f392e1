#pragma once
// `whatif`: every selected gear at other oil temperatures beside the case's nominal one: the
// verdict over that temperature's drag map, what flips against the nominal, and a failing gear's
// nearest feasible designs at that temperature (design::check_at_temperature).

#include <optional>
#include <string>
#include <vector>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/commands/run_control.hpp"
#include "syncopt/design/nearest_fix.hpp"

namespace syncopt::commands {

struct WhatifOptions {
  std::optional<int> gear;         ///< nothing: every gear
  std::vector<double> oil_temps_c; ///< beside the nominal: 1 to cases::kMaxListElements, each in cases::kOilTemperatures, each once

  /// The first option outside what whatif accepts, or nothing.
  std::optional<OptionsError> problem() const;
  /// True when problem() finds none; else false with `why` naming the option and its range.
  bool IsValid(std::string* why) const;
};

struct WhatifGear {
  const model::Case* gear = nullptr;               ///< into the case set the result was computed from
  std::vector<design::TemperatureCheck> by_temperature; ///< in WhatifResult::temperatures_c's order
  cases::KeyAddress address;                           ///< how its fixes name its keys
};

struct WhatifResult {
  std::string source;                 ///< the case as results name it
  bool several_gears = false;         ///< the case holds more than one gear (fixes are gear-prefixed)
  std::vector<double> temperatures_c; ///< the nominal first, then the others (the nominal not twice)
  std::vector<WhatifGear> gears;
};

/// Throws OptionsError for options problem() refuses, parallel::Cancelled once run.cancel is set.
WhatifResult whatif(const cases::CaseSet& set, const WhatifOptions& options, const RunControl& run = {});

} // namespace syncopt::commands
