#pragma once
// Part of the CVODE adapter (included by integrator.cpp only): the Newton matrix and its
// direct solver, in Eigen storage of fixed largest size (at most kMaxStates states). Debian 12's
// SUNDIALS 6.4 is built without optimisation: its dense LU spent about 3.5k instructions on
// one 11-state back substitution, and its matrix copy and shift another 8 % of an engagement.

#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

namespace syncopt::model::cvode {

inline constexpr int kMaxStates = 16;

/// An n x n matrix (n <= kMaxStates), zero, column-major.
SUNMatrix new_matrix(sunindextype n, SUNContext context);

/// Column j of a matrix made by new_matrix, n contiguous values.
double* matrix_column(SUNMatrix a, sunindextype j);

/// LU with partial pivoting of a new_matrix matrix; a zero pivot is SUNLS_LUFACT_FAIL.
SUNLinearSolver new_dense_solver(SUNContext context);

} // namespace syncopt::model::cvode
