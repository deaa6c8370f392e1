#pragma once
// `maps`: one gear's design point on the dimensionless maps (Pi_C, Pi_I at its radius ratio) and,
// when asked, the drag map of every gear of the case (Pi_D over engine speed).

#include <optional>
#include <string>
#include <vector>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/commands/run_control.hpp"
#include "syncopt/model/drag_map.hpp"

namespace syncopt::commands {

struct MapsOptions {
  std::optional<int> gear;           ///< nothing: the case's default gear
  bool drag_of_every_gear = false;   ///< also each gear's drag map at its own temperatures and speeds

  std::optional<OptionsError> problem() const;
  bool IsValid(std::string* why) const;
};

struct MapsResult {
  std::string source;
  const model::Case* gear = nullptr; ///< into the case set it was computed from
  double pi_cone = 0, pi_index = 0;  ///< model.md's Pi_C and Pi_I of the design
  double radius_ratio = 0;           ///< R_I / R_C: the ratio the Pi_I map is drawn at
  std::vector<model::DragMapPoint> drag_points; ///< every gear's, in the case's order (drag_of_every_gear)
};

MapsResult maps(const cases::CaseSet& set, const MapsOptions& options, const RunControl& run = {});

} // namespace syncopt::commands
