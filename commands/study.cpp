#include "syncopt/commands/study.hpp"

#include <chrono>

#include "syncopt/commands/option_rules.hpp"
#include "syncopt/parallel/work_pool.hpp"

namespace syncopt::commands {

std::optional<OptionsError> StudyOptions::problem() const {
  if (vary.empty()) return OptionsError("vary", "give at least one uncertain key, e.g. cone.friction_dynamic=normal:0.01");
  if (samples < 1 || samples > study::kMaxSamples)
    return OptionsError("samples", std::to_string(samples) + " is outside [1, " + std::to_string(study::kMaxSamples) + "]");
  return alignment_problem("alignment_rad", alignment_rad);
}

bool StudyOptions::IsValid(std::string* why) const { return is_valid(problem(), why); }

PlannedStudy plan_study(const cases::CaseSet& set, const StudyOptions& options,
                        const std::vector<std::pair<std::string, std::string>>& identity) {
  if (const std::optional<OptionsError> p = options.problem()) throw *p;
  const model::Case& nominal = set.gear(options.gear.value_or(set.default_gear));
  study::StudyPlan plan;
  plan.gear = nominal.gear.number;
  plan.samples = options.samples;
  plan.seed = options.seed;
  plan.sampling = options.sampling;
  plan.keys = options.vary;
  plan.alignment_rad = options.alignment_rad;
  plan.margins = options.margins;
  study::Sampler sampler(plan, nominal);
  std::string fingerprint = study::study_fingerprint(sampler, identity);
  return {std::move(sampler), std::move(fingerprint)};
}

StudyResult run_study(const PlannedStudy& planned, const std::filesystem::path& csv, bool resume, const RunControl& run,
                      study::RemoteWorkers* remote) {
  study::StudyOptions o;
  o.threads = run.threads > 0 ? run.threads : parallel::default_threads(); // 0: every core, as RunControl says
  o.resume = resume;
  o.fingerprint = planned.fingerprint;
  o.cancel = run.cancel;
  bool began = false;
  const auto t0 = std::chrono::steady_clock::now();
  StudyResult out;
  out.ran = study::run_study(planned.sampler, csv, o, [&](const study::Progress& p) {
    if (!run.progress) return;
    if (!began) run.progress(p.first, p.total, "");
    began = true;
    run.progress(p.done, p.total, "");
  }, remote);
  out.run_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.summary = study::summarise(planned.sampler, csv);
  if (run.progress && !began) run.progress(out.summary.samples, planned.sampler.samples(), ""); // a finished study resumed: nothing ran
  return out;
}

} // namespace syncopt::commands
