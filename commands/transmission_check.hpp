#pragma once
// `check --transmission`: the whole transmission over a drive cycle (docs/model.md section 16).
// Each synchroniser side is judged over the shifts the cycle makes into it (its directions and
// engine speeds, weighted by the cycle's counts) at the case's envelope temperatures, hot and
// cold by the envelope's rule, with every constraint of the registry (the package included); the
// cycle-weighted mean engagement time, the worst shift and each synchroniser's verdict follow
// from those sides. The text, JSON, report page and Python read this one result.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/commands/duty.hpp"
#include "syncopt/commands/run_control.hpp"
#include "syncopt/constraints/assessment.hpp"
#include "syncopt/design/evaluation.hpp"

namespace syncopt::commands {

struct TransmissionCheckOptions {
  DutyOptions duty; ///< the drive cycle and its preselection rule

  std::optional<OptionsError> problem() const { return duty.problem(); }
  bool IsValid(std::string* why) const { return is_valid(problem(), why); }
};

/// One side's shifts over the cycle, as its envelope weighs them (M44): the engagements the drag
/// model can place (from a gear driving on the other half), by direction and engine speed.
struct SideShifts {
  int up = 0, down = 0;                    ///< simulated engagements by direction
  int from_neutral = 0;                    ///< engagements with no gear driving: counted, not simulated
  int other_shift = 0;                     ///< of up and down, engagements into the gear from another than gear -+ 1 (a skip shift), simulated as the adjacent one
  int up_crossings = 0, down_crossings = 0; ///< of up and down, those that cross the sleeve from its other gear (M47)
  int crossing_from = 0;                   ///< that other gear (0: none crosses)
  std::vector<double> engine_speeds_rad_s; ///< each speed bin's mean speed (to 10 rpm), ascending
  std::vector<double> speed_weights;       ///< each bin's count
  int simulated() const { return up + down; }
  int crossings() const { return up_crossings + down_crossings; }
};

/// The side's shifts from the cycle's engagements and their placing (duty()'s result).
SideShifts side_shifts(const model::Transmission& t, int gear, const DutyResult& duty);

/// The gear's case judged over its cycle shifts: the envelope's speeds, weights and directions
/// replaced by the cycle's, its temperatures, friction corners, alignments and time limits kept;
/// a direction most of whose engagements cross the sleeve starts at its other gear's engaged
/// position, that gear's travel in `set` (M47). A side the cycle never engages keeps the case's
/// own envelope.
model::Case with_cycle_envelope(const model::Case& c, const SideShifts& shifts, const cases::CaseSet& set);

/// One side at one envelope temperature.
struct SideCell {
  double oil_temperature_k = 0;
  bool cold = false;           ///< below envelope.cold_below_c: held to cold_time_limit_ms
  double time_limit_s = 0;
  int points = 0, engaged_points = 0; ///< of the side's points at this temperature (shift x speed x corner)
  double mean_time_s = 0;      ///< weighted over the points (their cycle weights)
  double worst_time_s = 0;     ///< the slowest engaged alignment of any point
  std::string failing;         ///< the first point that fails its limit: its label and outcome ("" none)
  bool ok() const { return failing.empty(); }
};

struct TransmissionSide {
  int gear = 0, shaft = 0;
  std::string synchroniser;        ///< "" in a file without [synchronisers]
  SideShifts shifts;
  double weight = 0;               ///< its share of the cycle's simulated engagements
  bool cycle_envelope = false;     ///< false: the cycle never engages it; judged over the case's envelope
  model::Case scoped;              ///< the gear with its cycle envelope (what its verdict judges)
  design::DesignEvaluation evaluation;    ///< its points
  constraints::GearAssessment assessment; ///< the verdict: every constraint, the design shift, every point
  std::vector<SideCell> cells;     ///< one per envelope temperature, in the case's order
  double mean_time_s() const { return evaluation.objective_s; } ///< weighted over its points
};

struct SynchroniserVerdict {
  std::string name;
  std::vector<int> gears;
  bool feasible = true;            ///< every side is
  double package_margin = 0;       ///< the smallest of its sides' package margins
  int package_gear = 0;            ///< the side it belongs to
};

struct TransmissionCheckResult {
  std::string source;
  DutyResult duty;
  std::vector<double> temperatures_k;     ///< the envelope's, the matrix's columns
  std::vector<TransmissionSide> sides;    ///< every gear, in order
  std::vector<SynchroniserVerdict> synchronisers; ///< the file's, in its order (none: none)
  double mean_time_s = 0;                 ///< the cycle-weighted mean over the sides (M45)
  int worst_side = -1;                    ///< index of the side with the slowest point
  std::string worst_point;                ///< its label
  double worst_time_s = 0;
  bool feasible = true;                   ///< every side is
  std::string acceptance;                 ///< the hot and cold rule, in words

  /// Over the sides: the engagements simulated, those of them crossing a sleeve from its other
  /// gear (M47), and those from neutral at rest (counted, not simulated).
  struct Counts {
    int simulated = 0, crossing = 0, from_neutral = 0;
  };
  Counts counts() const;
};

/// Counts and places the cycle (duty()), then judges every side over its cycle envelope.
/// run.progress counts the sides; throws OptionsError, cases::CaseError for a bad cycle, and
/// OptionsError for a case without an envelope (its temperatures, limits and corners).
TransmissionCheckResult check_transmission(const cases::CaseSet& set, const TransmissionCheckOptions& options,
                                           const RunControl& run = {});

} // namespace syncopt::commands
