#pragma once
// Part of the CVODE adapter (included by integrator.cpp only): a serial N_Vector whose
// kernels are compiled with the project. Debian 12 ships SUNDIALS 6.4 built without
// optimisation (its N_VLinearSum_Serial keeps every variable on the stack: about 20
// instructions per element), and the vector kernels were 40 % of an engagement's instructions.
// SUNDIALS takes user vectors through its operation table; the arithmetic is the serial one.

#include <nvector/nvector_serial.h>

namespace syncopt::model::cvode {

/// A new vector of n elements that owns its data.
N_Vector new_vector(sunindextype n, SUNContext context);

/// A vector over n elements of caller-owned storage.
N_Vector wrap_vector(sunindextype n, double* data, SUNContext context);

} // namespace syncopt::model::cvode
