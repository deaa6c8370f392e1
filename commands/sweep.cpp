#include "syncopt/commands/sweep.hpp"

#include <exception>
#include <memory>
#include <mutex>

#include "syncopt/cases/number_text.hpp"
#include "syncopt/model/drag_torque.hpp"
#include "syncopt/parallel/work_pool.hpp"

namespace syncopt::commands {

std::optional<OptionsError> SweepOptions::problem() const {
  if (param.empty()) return OptionsError("param", "give the case key to vary, e.g. cone.angle_deg");
  if (values.empty()) return OptionsError("values", "give at least one value of " + param);
  if (values.size() > cases::kMaxListElements)
    return OptionsError("values", "a list of " + std::to_string(values.size()) + " values; accepted at most " +
                                      std::to_string(cases::kMaxListElements));
  for (std::size_t i = 0; i < values.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (values[i] == values[j])
        return OptionsError("values", "value " + std::to_string(i + 1) + " ('" + values[i] + "') repeats value " + std::to_string(j + 1) +
                                          "; give each value once");
  return std::nullopt;
}

bool SweepOptions::IsValid(std::string* why) const { return is_valid(problem(), why); }

namespace {

// At most `samples` of the trace, evenly kept, the first and the last among them.
void thin(std::vector<model::TraceSample>& trace, std::size_t samples) {
  if (trace.size() <= samples || samples < 2) return;
  std::vector<model::TraceSample> kept;
  kept.reserve(samples);
  for (std::size_t k = 0; k < samples; ++k) kept.push_back(trace[k * (trace.size() - 1) / (samples - 1)]);
  trace = std::move(kept);
}

} // namespace

SweepResult sweep(const cases::CaseSource& source, const std::vector<std::string>& sets, const SweepOptions& options, const RunControl& run) {
  if (const std::optional<OptionsError> p = options.problem()) throw *p;
  const std::size_t n = options.values.size();
  SweepResult out;
  out.param = options.param;
  out.cases.resize(n);
  // Resolving is a fifth of a point's work, so it runs on the pool too; the first bad value in
  // order is the one reported, whatever the thread count.
  std::vector<std::exception_ptr> refused(n);
  std::vector<std::string> names(n);
  parallel::run_parallel(n, run.threads, [&](std::size_t i) {
    if (run.cancel) run.cancel->throw_if_cancelled();
    std::vector<std::string> all = sets;
    all.push_back(options.param + "=" + options.values[i]);
    try {
      const cases::CaseSet set = source.resolve(all);
      out.cases[i] = set.gear(options.gear.value_or(set.default_gear));
      names[i] = set.source;
    } catch (const cases::CaseError& e) {
      refused[i] = std::make_exception_ptr(VariantError(e, i));
    }
  });
  for (const std::exception_ptr& e : refused)
    if (e) std::rethrow_exception(e);
  out.source = names.back();
  out.gear = out.cases.front().gear.number;
  // A drag table serves every following value that leaves the drag's inputs alone.
  std::vector<std::shared_ptr<const model::ShiftDrag>> drags(n);
  std::vector<std::size_t> first_with_drag(n);
  std::vector<std::size_t> distinct;
  for (std::size_t i = 0; i < n; ++i) {
    first_with_drag[i] = i > 0 && model::same_shift_drag(out.cases[i], out.cases[first_with_drag[i - 1]]) ? first_with_drag[i - 1] : i;
    if (first_with_drag[i] == i) distinct.push_back(i);
  }
  parallel::run_parallel(distinct.size(), run.threads, [&](std::size_t k) {
    if (run.cancel) run.cancel->throw_if_cancelled();
    drags[distinct[k]] = model::make_shift_drag(out.cases[distinct[k]]);
  });
  std::vector<model::EngagementResult> results(n);
  std::vector<char> ran(n, 0);
  std::mutex lock;
  std::size_t done = 0;
  if (run.progress) run.progress(0, n, "");
  parallel::run_parallel(n, run.threads, [&](std::size_t i) {
    if (run.cancel && run.cancel->cancelled()) return; // the values simulated so far are kept
    model::SimulationOptions sim;
    sim.record_trace = options.trace_samples > 0;
    results[i] = model::EngagementSimulator(out.cases[i], *drags[first_with_drag[i]], sim).simulate();
    thin(results[i].trace, options.trace_samples); // memory bounded by the number of values
    ran[i] = 1;
    if (run.progress) {
      std::lock_guard<std::mutex> hold(lock);
      run.progress(++done, n, "");
    }
  });
  for (std::size_t i = 0; i < n; ++i) {
    if (ran[i]) out.points.push_back({options.values[i], std::move(results[i])});
    else out.not_run.push_back(options.values[i]);
  }
  out.interrupted = run.cancel && run.cancel->cancelled();
  return out;
}

} // namespace syncopt::commands
