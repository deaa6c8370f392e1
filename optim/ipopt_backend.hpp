#pragma once
// The one adapter to Ipopt 3.11: no other file includes an Ipopt header.
// Ipopt with MUMPS is not thread-safe: every solve holds one process-wide lock.

#include "syncopt/optim/backend.hpp"

namespace syncopt::optim {

/// Its row of the back-end table.
BackendInfo describe_ipopt();

} // namespace syncopt::optim
