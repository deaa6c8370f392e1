#pragma once
// The one adapter to NLopt 2.7.1: no other file includes nlopt.hpp.

#include "optim/recorder.hpp"

namespace syncopt::optim {

struct BackendOutcome {
  SolveStatus status = SolveStatus::Failed; ///< converged, iteration_limit, failed (infeasible: Ipopt only)
  std::string message;
  std::vector<double> u; ///< scaled point the back end returned
  std::vector<double> multipliers;
};

/// One local (or global + polish) solve from scaled start u0.
BackendOutcome nlopt_solve(Recorder& rec, const SolverOptions& options, const std::vector<double>& u0);

std::string nlopt_version();

} // namespace syncopt::optim
