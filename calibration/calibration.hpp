#pragma once
// Fitting case values to measured engagements (`syncopt calibrate`) and comparing a case with
// them without fitting (`syncopt validate`). Weighted least squares over every channel of every
// trace of a manifest, the traces sharing the fitted values; the answer's uncertainty from the
// Gauss-Newton covariance. The model runs as every command runs it: the case resolved with the
// fitted values as `--set` overrides, so a value outside the schema's range is a failed point.

#include <algorithm>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "syncopt/calibration/manifest.hpp"
#include "syncopt/calibration/measured_trace.hpp"
#include "syncopt/cases/case_loader.hpp"
#include "syncopt/model/drag_torque.hpp"
#include "syncopt/optim/least_squares.hpp"

namespace syncopt::calibration {

/// `--fit KEY[=LOW:HIGH]`: a case key to fit, its bounds in file units (default: the schema's range).
struct FitKey {
  std::string key;
  std::optional<double> low, high;
};
/// Parses one key to fit, KEY or KEY=LOW:HIGH; common::InputError ("fit") naming the key's accepted range.
FitKey parse_fit_key(std::string_view text);

struct CalibrationOptions {
  std::vector<FitKey> fit;
  optim::LeastSquaresOptions solver;
};

/// One channel of one trace, measured against simulated.
struct ChannelComparison {
  Channel channel;
  std::size_t samples = 0;
  double rms = 0, max_abs = 0;  ///< of simulated - measured, in the channel's unit
  double noise_sd = 0;          ///< the weight's standard deviation (given, or estimated from the residuals)
  bool noise_estimated = false;
  std::optional<double> tolerance; ///< the manifest's RMS tolerance
};

/// A phase end found the same way in both traces: the first time a channel crosses its threshold.
struct PhaseEndComparison {
  std::string what;  ///< "cone_contact", "synchronism", "end_stop"
  std::optional<double> measured_s, simulated_s; ///< on the rig's clock; nothing: not reached
};

struct TraceComparison {
  std::string source;
  int gear = 0;
  model::Outcome outcome = model::Outcome::Engaged; ///< the simulated engagement's
  double time_offset_s = 0;
  bool time_offset_fitted = false;
  std::vector<ChannelComparison> channels;
  std::vector<PhaseEndComparison> phase_ends;
  std::optional<double> phase_tolerance_s;
  /// The compared samples, for figures: time (rig's clock), then per channel measured and simulated.
  std::vector<double> time_s;
  std::vector<std::vector<double>> measured, simulated;
  bool within_tolerance() const; ///< every tolerance the manifest states met (true when it states none)
  bool tolerance_given() const;  ///< the manifest states an RMS or a phase tolerance for this trace
  bool engaged() const { return outcome == model::Outcome::Engaged; }
  /// The verdict `validate` gives: every stated tolerance met and the simulated shift engaged; a
  /// trace without tolerances passes on the engagement alone (its RMS against the noise is said).
  bool validated() const { return engaged() && within_tolerance(); }
};

struct FittedValue {
  std::string key;   ///< a case key, or "trace[N].time_offset_ms"
  std::string unit;
  double start = 0, value = 0;
  double lower = 0, upper = 0;
  double standard_error = 0; ///< inf: not determined
  double low95 = 0, high95 = 0;
  bool at_bound = false;
  /// Where a relation of the case (static friction >= dynamic, ...) keeps the value inside the
  /// range asked, its message for the lower and the upper end, and the key it names (the one to
  /// set to free the value); empty where the range's own end holds.
  std::string lower_relation, upper_relation;
  std::string lower_relation_key, upper_relation_key;
  /// The relation that stopped the fit, where the value ended at such an end.
  const std::string& stopping_relation() const { return value - lower <= upper - value ? lower_relation : upper_relation; }
  const std::string& stopping_relation_key() const { return value - lower <= upper - value ? lower_relation_key : upper_relation_key; }
};

struct CalibrationResult {
  /// Converged with every value inside its range: the values are estimates. A value that ended
  /// at a bound (its range's, or a relation's) is where the fit was stopped, not where the
  /// traces put it; `calibrate` exits 1 then, as for a fit that did not converge.
  bool estimates() const {
    return status == optim::FitStatus::Converged && std::none_of(values.begin(), values.end(), [](const FittedValue& v) { return v.at_bound; });
  }
  std::vector<FittedValue> values;
  Eigen::MatrixXd correlation;
  std::vector<std::string> warnings; ///< identifiability and fit quality, each a sentence
  optim::FitStatus status = optim::FitStatus::Failed;
  std::string message;
  int iterations = 0, evaluations = 0;
  double initial_cost = 0, cost = 0;
  std::size_t residual_count = 0;
  double residual_variance = 0;
  double condition_number = 0;
  std::vector<TraceComparison> traces;
  std::vector<std::string> overrides; ///< the fitted case values as --set overrides
  double wall_s = 0;
};

class CalibrationProblem;

/// The traces of a manifest read, checked against the case and ready to compare.
class Calibration {
 public:
  /// Reads every trace; throws cases::CaseError for a bad trace, an override that does not
  /// resolve, a trace far longer than t_max or a channel the case cannot simulate.
  Calibration(cases::CaseSource source, std::vector<std::string> set_overrides, Manifest manifest);

  CalibrationResult calibrate(const CalibrationOptions& options) const;
  /// The weighted residuals of the first stage (noise given, or 1 % of each channel's span) as
  /// the least-squares interface sees them: for measuring other solvers on the same problem.
  std::unique_ptr<optim::LeastSquaresProblem> least_squares_problem(const std::vector<FitKey>& fit) const;
  /// Every trace compared with the case as it is (the time offsets the manifest marks
  /// fit_time_offset fitted alone: the rig's trigger is no case value).
  std::vector<TraceComparison> validate() const;

  const Manifest& manifest() const { return manifest_; }
  const std::vector<MeasuredTrace>& traces() const { return traces_; }
  std::vector<std::string> notes() const; ///< ignored columns, said once each

 private:
  std::unique_ptr<CalibrationProblem> problem_for(const std::vector<FitKey>& fit) const;
  cases::CaseSource source_;
  std::vector<std::string> set_;
  Manifest manifest_;
  std::vector<MeasuredTrace> traces_;
  std::vector<model::Case> trace_cases_; ///< per trace: the case with the command line's and the trace's overrides, its gear
};

/// One simulated engagement of `trace_case` with `drag` resampled at a trace's times (rig's
/// clock = model time + offset): the comparison without weights.
TraceComparison compare_trace(const model::Case& trace_case, const model::ShiftDrag& drag, const TraceEntry& entry, const MeasuredTrace& trace,
                              double time_offset_s);

} // namespace syncopt::calibration
