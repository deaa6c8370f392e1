#include "syncopt/commands/feasibility.hpp"

#include <mutex>

#include "syncopt/parallel/work_pool.hpp"

namespace syncopt::commands {

FeasibilityEvidence feasibility_evidence(const cases::CaseSet& set, const CheckResult& checked, const RunControl& run) {
  const std::vector<const model::Case*> gears = checked.scoped_gears();
  FeasibilityEvidence out;
  out.sensitivities.resize(gears.size());
  out.windows.resize(gears.size());
  design::WindowOptions window;
  window.coarse = kReportWindowCoarse;
  window.solver.max_evaluations = kReportWindowEvaluations;
  // A gear's sensitivities and its window are two items of one pool: with two gears or more
  // every worker has work.
  std::mutex lock;
  std::size_t done = 0;
  const std::size_t total = 2 * gears.size();
  if (run.progress) run.progress(0, total, "");
  parallel::run_parallel(total, run.threads, [&](std::size_t k) {
    if (run.cancel) run.cancel->throw_if_cancelled();
    const std::size_t i = k / 2;
    if (k % 2 == 0) out.sensitivities[i] = design::sensitivity(*gears[i], design::Objective::Design, gears[i]->requirements.check_alignments);
    else
      out.windows[i] = design::design_window(*gears[i], design::design_variable_index("cone.angle_deg"),
                                             design::design_variable_index("chamfer.angle_deg"), window);
    if (run.progress) {
      std::lock_guard<std::mutex> hold(lock);
      run.progress(++done, total, "gear " + std::to_string(gears[i]->gear.number) + (k % 2 == 0 ? " sensitivities" : " design window") + " done");
    }
  });
  out.assumed = cases::assumed_values_of_file(set.source);
  return out;
}

} // namespace syncopt::commands
