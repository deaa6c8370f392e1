#pragma once
// `calibrate` and `validate`: measured engagements (a manifest of traces) against the case. One
// fits case values to them (calibration::Calibration::calibrate); the other compares the case as
// it is, channel by channel, with a verdict.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "syncopt/calibration/calibration.hpp"
#include "syncopt/cases/case_loader.hpp"
#include "syncopt/commands/run_control.hpp"

namespace syncopt::commands {

inline constexpr double kMinLossScale = 0.1, kMaxLossScale = 100;
inline constexpr int kMaxCalibrationIterations = 1000, kMinSimulations = 10, kMaxSimulations = 1000000;

struct CalibrateOptions {
  std::vector<calibration::FitKey> fit;            ///< the keys to fit: at least one (calibration::parse_fit_key reads them)
  optim::RobustLoss loss = optim::RobustLoss::None;
  double loss_scale = 3;                           ///< where the robust loss begins [standard deviations]: kMinLossScale to kMaxLossScale
  int max_iterations = 50;                         ///< per stage: 1 to kMaxCalibrationIterations
  int max_simulations = 5000;                      ///< per stage, differences included: kMinSimulations to kMaxSimulations

  std::optional<OptionsError> problem() const;
  bool IsValid(std::string* why) const;
};

struct CalibrateResult {
  std::string source;                       ///< the case as results name it
  int gear = 0;                             ///< the first trace's gear: the one the fitted case file is written for
  calibration::CalibrationResult result;
};

/// After each iteration of the fit: its number and the best values so far, in the fit's order and
/// the keys' SI units (for a front end's "best so far" on interruption).
using BestSoFar = std::function<void(int iteration, const std::vector<double>& best)>;

/// `source` resolved with `sets` is the case the traces of `manifest` are fitted to. run.say is
/// told each note of the traces (ignored columns) before the fit; run.progress counts iterations
/// of at most max_iterations; run.cancel ends the fit with the best point so far. Throws
/// OptionsError, cases::CaseError for a bad manifest or trace.
CalibrateResult calibrate(const cases::CaseSource& source, const std::vector<std::string>& sets, const std::filesystem::path& manifest,
                          const CalibrateOptions& options, const RunControl& run = {}, const BestSoFar& best_so_far = {});

struct ValidateResult {
  std::string source;
  std::vector<calibration::TraceComparison> traces; ///< in the manifest's order
  bool validated = true;        ///< every trace's shift engages and meets every tolerance the manifest states
  bool tolerance_given = false; ///< the manifest states a tolerance for some trace
  bool within_tolerance = true; ///< every stated tolerance met (meaningful only where one is given)
  bool all_engaged = true;      ///< every simulated shift engages
};

/// Every trace of `manifest` compared with the case as it is. run.say is told the traces' notes.
ValidateResult validate(const cases::CaseSource& source, const std::vector<std::string>& sets, const std::filesystem::path& manifest,
                        const RunControl& run = {});

} // namespace syncopt::commands
