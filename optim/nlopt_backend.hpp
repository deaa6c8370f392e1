#pragma once
// The one adapter to NLopt 2.7.1: no other file includes nlopt.hpp.

#include "syncopt/optim/backend.hpp"

namespace syncopt::optim {

/// Its row of the back-end table: one local (or global + polish) solve per start.
BackendInfo describe_nlopt();

} // namespace syncopt::optim
