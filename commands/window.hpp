#pragma once
// `window`: each selected gear's design window in the plane of two design variables
// (design::design_window): the zero-margin line of every condition, the feasible share of the
// plane, the case's design, the plane's fastest design and the nearest feasible one.

#include <optional>
#include <string>
#include <vector>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/commands/run_control.hpp"
#include "syncopt/design/window.hpp"

namespace syncopt::commands {

struct WindowOptions {
  std::optional<int> gear;                          ///< nothing: every gear
  std::string x = "cone.angle_deg", y = "chamfer.angle_deg"; ///< two different design variables (case key or name)
  int fine = 81;                                    ///< closed-form grid per side: 5 to 401
  int coarse = 11;                                  ///< simulated grid per side: 3 to 41
  bool markers = true;                              ///< search the plane's fastest design and the nearest feasible one

  std::optional<OptionsError> problem() const;
  bool IsValid(std::string* why) const;
};

struct WindowResult {
  std::string source;
  WindowOptions options;                    ///< as run
  std::vector<design::DesignWindow> windows; ///< in the case's order
};

/// The gears one after another, each grid's simulations on run.threads.
WindowResult window(const cases::CaseSet& set, const WindowOptions& options, const RunControl& run = {});

} // namespace syncopt::commands
