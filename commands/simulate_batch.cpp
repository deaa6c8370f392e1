#include "syncopt/commands/simulate_batch.hpp"

#include <exception>
#include <mutex>

#include "syncopt/model/drag_torque.hpp"
#include "syncopt/parallel/work_pool.hpp"

namespace syncopt::commands {

std::optional<OptionsError> BatchOptions::problem() const {
  if (variants.size() > kMaxBatchVariants)
    return OptionsError("variants", std::to_string(variants.size()) + " variants; accepted at most " + std::to_string(kMaxBatchVariants));
  return std::nullopt;
}

bool BatchOptions::IsValid(std::string* why) const { return is_valid(problem(), why); }

std::vector<BatchItem> simulate_batch(const cases::CaseSource& source, const std::vector<std::string>& sets, const BatchOptions& options,
                                      const RunControl& run) {
  if (const std::optional<OptionsError> p = options.problem()) throw *p;
  const std::size_t n = options.variants.size();
  std::vector<BatchItem> out(n);
  std::vector<std::exception_ptr> refused(n);
  parallel::run_parallel(n, run.threads, [&](std::size_t i) {
    if (run.cancel) run.cancel->throw_if_cancelled();
    std::vector<std::string> own = sets;
    own.insert(own.end(), options.variants[i].begin(), options.variants[i].end());
    try {
      out[i].set = source.resolve(own);
      out[i].gear = out[i].set.gear(options.gear.value_or(out[i].set.default_gear)).gear.number;
    } catch (const cases::CaseError& e) {
      refused[i] = std::make_exception_ptr(VariantError(e, i));
    }
  });
  for (const std::exception_ptr& e : refused)
    if (e) std::rethrow_exception(e);
  std::mutex lock;
  std::size_t done = 0;
  if (run.progress) run.progress(0, n, "");
  parallel::run_parallel(n, run.threads, [&](std::size_t i) {
    if (run.cancel) run.cancel->throw_if_cancelled();
    const model::Case& c = out[i].set.gear(out[i].gear);
    const auto drag = model::make_shift_drag(c);
    out[i].result = model::EngagementSimulator(c, *drag, {}).simulate();
    if (run.progress) {
      std::lock_guard<std::mutex> hold(lock);
      run.progress(++done, n, "");
    }
  });
  return out;
}

} // namespace syncopt::commands
