#pragma once
// `check`: every selected gear's verdict over its scope (the design shift at its alignments, the
// severe shift, the drag map at the run's temperatures) and, for a failing gear, its nearest
// feasible designs. The feasibility report and every output of `check` read this one result.

#include <optional>
#include <string>
#include <vector>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/commands/run_control.hpp"
#include "syncopt/constraints/assessment.hpp"
#include "syncopt/design/drag_knobs.hpp"
#include "syncopt/design/nearest_fix.hpp"

namespace syncopt::commands {

/// A drawing tolerance a fix must hold at both ends (issue 40 item 2).
struct FixTolerance {
  std::string key;         ///< a design variable's case key: "chamfer.angle_deg"
  double plus_minus = 0;   ///< in the key's unit; finite, > 0, below half the span of the gear's bounds
};

/// The largest --fix-margin [%]: a buffer beyond it asks more than any synchroniser gives.
inline constexpr double kMaxFixMarginPct = 50;

struct CheckOptions {
  std::optional<int> gear;         ///< nothing: every gear
  std::vector<double> oil_temps_c; ///< the drag map's temperatures; empty: the case's constraints.oil_temps_c. At most
                                   ///< cases::kMaxListElements, each in cases::kOilTemperatures, each once
  double fix_margin_pct = 0;       ///< a failing gear's fixes keep every condition this far above its required margin, [0, kMaxFixMarginPct]
  std::vector<FixTolerance> tolerances; ///< and hold at every corner of these; one per design variable at most

  std::optional<OptionsError> problem() const;
  /// What the fixes of `gear` must hold (its bounds decide whether a tolerance fits); throws OptionsError.
  design::FixRequirements fix_requirements(const model::Case& gear) const;
  bool IsValid(std::string* why) const;
};

struct CheckedGear {
  model::Case scoped;                      ///< the gear with the run's temperatures written in (what every output judges)
  constraints::GearAssessment assessment;
  std::vector<design::DesignFix> fixes;    ///< a failing gear's nearest feasible designs; empty for a feasible one
  design::KnobTable knobs;                 ///< where no design in the bounds carries the drag (proven), the drag model's knobs
  cases::KeyAddress address;               ///< how its fixes name its keys
};

struct CheckResult {
  std::string source;
  bool several_gears = false; ///< the case holds more than one gear (fixes are gear-prefixed)
  bool feasible = true;       ///< every checked gear is
  std::vector<CheckedGear> gears;

  /// The scoped gears, in order (pointers into `gears`: valid while this result lives unchanged).
  std::vector<const model::Case*> scoped_gears() const;
  std::vector<constraints::GearAssessment> assessments() const;
  std::vector<std::vector<design::DesignFix>> all_fixes() const;
};

/// run.progress counts the gears assessed; run.say, if given, is told of each failing gear's fix
/// search as it begins. Throws OptionsError, or parallel::Cancelled once run.cancel is set.
CheckResult check(const cases::CaseSet& set, const CheckOptions& options, const RunControl& run = {});

} // namespace syncopt::commands
