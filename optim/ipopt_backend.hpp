#pragma once
// The one adapter to Ipopt 3.11: no other file includes an Ipopt header.
// Ipopt with MUMPS is not thread-safe: every solve holds one process-wide lock.

#include "optim/nlopt_backend.hpp"
#include "optim/recorder.hpp"

namespace syncopt::optim {

BackendOutcome ipopt_solve(Recorder& rec, const SolverOptions& options, const std::vector<double>& u0);

std::string ipopt_version();

} // namespace syncopt::optim
