#pragma once
// `life`: each gear's lining over a life of a drive cycle (docs/model.md section 18): the friction
// work per km duty prices (M43), the stack's wear (M51)-(M52), the reserve and coating used over
// the distance and the km until either is gone (M53).

#include <optional>
#include <string>
#include <vector>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/cases/number_text.hpp"
#include "syncopt/commands/duty.hpp"
#include "syncopt/commands/run_control.hpp"
#include "syncopt/constraints/constraint.hpp"
#include "syncopt/life/burst.hpp"
#include "syncopt/life/wear.hpp"
#include "syncopt/model/engagement.hpp"

namespace syncopt::commands {

/// The distance a life may be judged over, km (as vehicle.life_km).
inline constexpr cases::NumberRule kLifeDistanceKm{1, 1e7, "km"};

/// Without a cycle and counts, each lined gear's `lining.engagements_per_km`, each engagement its
/// design shift (simulated).
struct LifeOptions {
  DutyOptions duty;                 ///< the cycle or counts whose friction work per km wears the linings; neither: per gear
  std::optional<double> distance_m; ///< the life judged; absent: the case's vehicle.life_km

  std::optional<OptionsError> problem() const;
  bool IsValid(std::string* why) const;
};

struct GearLife {
  int gear = 0;
  std::string synchroniser;             ///< its [synchronisers.NAME] ("" without)
  double engagements_per_km = 0;        ///< up and down
  double friction_work_j_per_km = 0;    ///< (M43) over the engagements that synchronise
  int unsynchronised = 0;               ///< engagements whose work is not counted (the cone cannot synchronise)
  std::vector<life::FrictionSurface> surfaces; ///< (M51); empty without [lining]
  std::optional<life::LiningLife> lining;      ///< (M53); none without [lining]
  std::optional<constraints::ConstraintResult> worn_lock; ///< cone_lock_end_of_life (M58), as check judges it; none without [lining]
  /// The design shift of the synchroniser worn to its end of life (M62): its engagement time,
  /// or how it fails; none without [lining] or where the worn ring reaches the gear's teeth.
  std::optional<model::EngagementResult> worn_shift;
  bool worn_teeth_reached = false;
  /// blocking (T_B / T_C at the low end of the scatter) of the worn synchroniser, its dynamic cone
  /// friction changed by wear (M63); none without [lining].
  std::optional<constraints::ConstraintResult> worn_blocking;
  std::optional<life::DesignShiftBurst> burst;                   ///< the case's burst of design shifts (M60); none without one
  std::optional<constraints::ConstraintResult> ring_temperature; ///< as check judges the burst
};

struct LifeResult {
  std::string source;
  double distance_m = 0;
  bool distance_from_case = true;   ///< vehicle.life_km, else the option
  bool per_gear_counts = false;     ///< no cycle: each gear's lining.engagements_per_km at its design shift
  DutyResult duty;                  ///< the cycle's or counts' (empty with per-gear counts)
  std::vector<GearLife> gears;      ///< every gear, in order
  /// The lined gear that wears out first (its index in gears), if any wears out within the distance.
  std::optional<std::size_t> first_worn() const;
  bool every_lined_gear_outlives() const { return !first_worn(); }
};

/// Throws OptionsError for options outside their ranges, a case with no [lining] on any gear, no
/// distance (neither the option nor vehicle.life_km), or without a cycle a lined gear without
/// lining.engagements_per_km; cases::CaseError for a bad cycle.
LifeResult life(const cases::CaseSet& set, const LifeOptions& options, const RunControl& run = {});

} // namespace syncopt::commands
