#pragma once
// `dragmap`: the peak drag opposing synchronisation per gear, shift direction, engine speed and
// oil temperature (model::drag_map); a single-gear case still maps every shift into its gear.

#include <optional>
#include <string>
#include <vector>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/commands/run_control.hpp"
#include "syncopt/model/drag_map.hpp"

namespace syncopt::commands {

struct DragMapOptions {
  std::optional<int> gear;          ///< nothing: every gear
  std::vector<double> oil_temps_c;  ///< empty: the first selected gear's oil; else as every list of temperatures
  int speeds = 50;                  ///< engine speeds from idle to maximum: cases::kMinMapSpeeds to cases::kMaxMapSpeeds

  std::optional<OptionsError> problem() const;
  bool IsValid(std::string* why) const;
};

struct DragMapResult {
  std::string source;
  std::vector<double> temperatures_c;     ///< as mapped
  std::vector<int> gears;                 ///< the mapped gears' numbers, in order
  std::vector<model::DragMapPoint> points;///< every gear's, in order; a point without an idle equilibrium has valid false
};

DragMapResult drag_map(const cases::CaseSet& set, const DragMapOptions& options, const RunControl& run = {});

} // namespace syncopt::commands
