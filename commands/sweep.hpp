#pragma once
// `sweep`: the paper's parameter study. One case value is varied; every value is resolved as
// `--set` resolves it, all of them before the first simulation, and simulated (a drag table
// serves every following value that leaves the drag's inputs alone).

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/commands/run_control.hpp"
#include "syncopt/commands/variant_error.hpp"
#include "syncopt/model/engagement.hpp"

namespace syncopt::commands {

struct SweepOptions {
  std::string param;               ///< the case key varied, as --set names it ("cone.angle_deg")
  std::vector<std::string> values; ///< its values in the key's file unit, as --set takes them: 1 to cases::kMaxListElements, each once
  std::optional<int> gear;         ///< nothing: the case's default gear
  std::size_t trace_samples = 0;   ///< 0: no trace; else each point's trace thinned to at most this many samples (ends kept)

  std::optional<OptionsError> problem() const;
  bool IsValid(std::string* why) const;
};

struct SweepPoint {
  std::string value; ///< as given
  model::EngagementResult result;
};

struct SweepResult {
  std::string source;             ///< the case as results name it
  std::string param;
  int gear = 0;
  std::vector<model::Case> cases; ///< each value's resolved gear, in the values' order
  std::vector<SweepPoint> points; ///< in the values' order; interrupted, only those simulated
  std::vector<std::string> not_run; ///< interrupted (RunControl::cancel): the values not simulated
  bool interrupted = false;        ///< RunControl::cancel was set during the run
};

/// Each value of `options` resolved from `source` with `sets` and then `param=value`; the first
/// value the case refuses, in order, is thrown as VariantError (its index in SweepOptions::values) before anything is simulated.
/// Cancelled (run.cancel) while simulating, the points simulated so far are returned with
/// `interrupted` and `not_run`; cancelled before, parallel::Cancelled.
SweepResult sweep(const cases::CaseSource& source, const std::vector<std::string>& sets, const SweepOptions& options,
                  const RunControl& run = {});

} // namespace syncopt::commands
