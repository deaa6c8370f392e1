#include "syncopt/commands/calibrate.hpp"

#include <iomanip>
#include <sstream>

#include "syncopt/common/text.hpp"
#include "syncopt/parallel/work_pool.hpp"

namespace syncopt::commands {
namespace {

std::string range_text(double low, double high) { return "[" + common::shortest_number(low) + ", " + common::shortest_number(high) + "]"; }
std::string range_text(int low, int high) { return "[" + std::to_string(low) + ", " + std::to_string(high) + "]"; }

calibration::Calibration traces_of(const cases::CaseSource& source, const std::vector<std::string>& sets, const std::filesystem::path& manifest,
                                   const RunControl& run) {
  calibration::Calibration cal(source, sets, calibration::read_manifest(manifest));
  if (run.say)
    for (const std::string& note : cal.notes()) run.say(note);
  return cal;
}

} // namespace

std::optional<OptionsError> CalibrateOptions::problem() const {
  if (fit.empty()) return OptionsError("fit", "name at least one case key to fit, e.g. cone.friction_dynamic");
  if (!(loss_scale >= kMinLossScale && loss_scale <= kMaxLossScale))
    return OptionsError("loss_scale", common::shortest_number(loss_scale) + " is outside " + range_text(kMinLossScale, kMaxLossScale));
  if (max_iterations < 1 || max_iterations > kMaxCalibrationIterations)
    return OptionsError("max_iterations", std::to_string(max_iterations) + " is outside " + range_text(1, kMaxCalibrationIterations));
  if (max_simulations < kMinSimulations || max_simulations > kMaxSimulations)
    return OptionsError("max_simulations", std::to_string(max_simulations) + " is outside " + range_text(kMinSimulations, kMaxSimulations));
  return std::nullopt;
}

bool CalibrateOptions::IsValid(std::string* why) const { return is_valid(problem(), why); }

CalibrateResult calibrate(const cases::CaseSource& source, const std::vector<std::string>& sets, const std::filesystem::path& manifest,
                          const CalibrateOptions& options, const RunControl& run, const BestSoFar& best_so_far) {
  if (const std::optional<OptionsError> p = options.problem()) throw *p;
  const calibration::Calibration cal = traces_of(source, sets, manifest, run);
  calibration::CalibrationOptions o;
  o.fit = options.fit;
  o.solver.loss = options.loss;
  o.solver.loss_scale = options.loss_scale;
  o.solver.max_iterations = options.max_iterations;
  o.solver.max_evaluations = options.max_simulations;
  o.solver.threads = run.threads > 0 ? run.threads : parallel::default_threads(); // 0: every core, as RunControl says
  o.solver.cancel = run.cancel;
  const std::size_t total = static_cast<std::size_t>(options.max_iterations);
  if (run.progress || best_so_far) {
    if (run.progress) run.progress(0, total, "");
    o.solver.progress = [&](int iteration, double cost, double step, const std::vector<double>& best) {
      if (run.progress) {
        std::ostringstream note;
        note << "cost " << std::setprecision(6) << cost << ", step " << step;
        run.progress(std::min<std::size_t>(static_cast<std::size_t>(iteration), total), total, note.str());
      }
      if (best_so_far) best_so_far(iteration, best);
    };
  }
  CalibrateResult out;
  const cases::CaseSet base = source.resolve(sets);
  out.source = base.source;
  out.result = cal.calibrate(o);
  out.gear = cal.manifest().traces.front().gear.value_or(base.default_gear);
  return out;
}

ValidateResult validate(const cases::CaseSource& source, const std::vector<std::string>& sets, const std::filesystem::path& manifest,
                        const RunControl& run) {
  const calibration::Calibration cal = traces_of(source, sets, manifest, run);
  if (run.cancel) run.cancel->throw_if_cancelled();
  ValidateResult out;
  out.source = source.resolve(sets).source;
  out.traces = cal.validate();
  for (const calibration::TraceComparison& t : out.traces) {
    out.validated = out.validated && t.validated();
    out.tolerance_given = out.tolerance_given || t.tolerance_given();
    out.within_tolerance = out.within_tolerance && t.within_tolerance();
    out.all_engaged = out.all_engaged && t.engaged();
  }
  return out;
}

} // namespace syncopt::commands
