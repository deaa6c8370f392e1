#pragma once
// `pareto`: one gear's trade-off front of the engagement time against a second measure
// (design::pareto_front): the fastest design, then the time minimised with the measure bounded
// at evenly spaced levels; dominated and infeasible points dropped, the knee marked.

#include <optional>
#include <string>
#include <vector>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/commands/run_control.hpp"
#include "syncopt/design/pareto.hpp"

namespace syncopt::commands {

struct ParetoOptions {
  std::optional<int> gear;                             ///< nothing: the case's default gear
  design::Measure measure = design::Measure::FrictionWork;
  int points = 10;                                     ///< of the front, its two ends included: 2 to 50
  std::vector<optim::Backend> backends;                ///< each solves every level, the better kept; empty: NLopt
  design::Objective objective = design::Objective::Design;
  int alignments = 8;                                  ///< of the design objective: 1 to design::kMaxAlignments
  int max_evaluations = 300;                           ///< per solve: design::kMinEvaluations to design::kMaxEvaluations

  std::optional<OptionsError> problem() const;
  bool IsValid(std::string* why) const;
};

struct ParetoResult {
  std::string source;
  ParetoOptions options;         ///< as run
  const model::Case* gear = nullptr; ///< into the case set it was computed from
  design::Front front;           ///< `interrupted` when run.cancel stopped it: the points solved before
  double baseline_s = 0;         ///< the case's design: its objective
  double baseline_measure = 0;   ///< and its measure
  double trade_off_tolerance = 0;///< design::has_trade_off's relative tolerance for this run
};

/// run.progress counts the solves (the note: the running solve's evaluations and best feasible
/// time); Ctrl-C (run.cancel) keeps the points solved so far.
ParetoResult pareto(const cases::CaseSet& set, const ParetoOptions& options, const RunControl& run = {});

} // namespace syncopt::commands
