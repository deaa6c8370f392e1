#include "syncopt/model/cvode_dense.hpp"

#include <Eigen/Dense>

namespace syncopt::model::cvode {

namespace {

using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxStates, kMaxStates>;
using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxStates, 1>;

Matrix& matrix_of(SUNMatrix a) { return *static_cast<Matrix*>(a->content); }

SUNMatrix_ID matrix_id(SUNMatrix) { return SUNMATRIX_CUSTOM; }
SUNMatrix clone_matrix(SUNMatrix a) { return new_matrix(matrix_of(a).rows(), a->sunctx); }
void destroy_matrix(SUNMatrix a) {
  if (!a) return;
  delete &matrix_of(a);
  a->content = nullptr;
  SUNMatFreeEmpty(a);
}
int zero(SUNMatrix a) {
  matrix_of(a).setZero();
  return SUNMAT_SUCCESS;
}
int copy(SUNMatrix from, SUNMatrix to) {
  matrix_of(to) = matrix_of(from);
  return SUNMAT_SUCCESS;
}
int scale_add_identity(double c, SUNMatrix a) { // A = c A + I
  Matrix& m = matrix_of(a);
  m *= c;
  m.diagonal().array() += 1.0;
  return SUNMAT_SUCCESS;
}
int matrix_space(SUNMatrix a, long* real_words, long* integer_words) {
  *real_words = static_cast<long>(matrix_of(a).size());
  *integer_words = 2;
  return SUNMAT_SUCCESS;
}

struct Solver {
  Eigen::PartialPivLU<Matrix> lu;
  sunindextype last_flag = 0;
};
Solver& solver_of(SUNLinearSolver s) { return *static_cast<Solver*>(s->content); }

SUNLinearSolver_Type solver_type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID solver_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int setup(SUNLinearSolver s, SUNMatrix a) {
  Solver& self = solver_of(s);
  self.lu.compute(matrix_of(a));
  // PartialPivLU does not report singularity: a zero pivot is what SUNDIALS' dense LU flags.
  const Matrix& factors = self.lu.matrixLU();
  for (Eigen::Index i = 0; i < factors.rows(); ++i)
    if (factors(i, i) == 0.0) return self.last_flag = i + 1, SUNLS_LUFACT_FAIL;
  return self.last_flag = 0, SUNLS_SUCCESS;
}
int solve(SUNLinearSolver s, SUNMatrix a, N_Vector x, N_Vector b, sunrealtype) {
  const auto n = matrix_of(a).rows();
  Eigen::Map<Vector>(N_VGetArrayPointer(x), n) = solver_of(s).lu.solve(Eigen::Map<const Vector>(N_VGetArrayPointer(b), n));
  return SUNLS_SUCCESS;
}
sunindextype last_flag(SUNLinearSolver s) { return solver_of(s).last_flag; }
int release(SUNLinearSolver s) {
  delete &solver_of(s);
  s->content = nullptr;
  SUNLinSolFreeEmpty(s);
  return SUNLS_SUCCESS;
}

} // namespace

SUNMatrix new_matrix(sunindextype n, SUNContext context) {
  if (n < 1 || n > kMaxStates) return nullptr;
  SUNMatrix a = SUNMatNewEmpty(context);
  if (!a) return nullptr;
  a->ops->getid = matrix_id;
  a->ops->clone = clone_matrix;
  a->ops->destroy = destroy_matrix;
  a->ops->zero = zero;
  a->ops->copy = copy;
  a->ops->scaleaddi = scale_add_identity;
  a->ops->space = matrix_space;
  a->content = new Matrix(Matrix::Zero(n, n));
  return a;
}

double* matrix_column(SUNMatrix a, sunindextype j) { return matrix_of(a).col(j).data(); }

SUNLinearSolver new_dense_solver(SUNContext context) {
  SUNLinearSolver s = SUNLinSolNewEmpty(context);
  if (!s) return nullptr;
  s->content = new Solver;
  s->ops->gettype = solver_type;
  s->ops->getid = solver_id;
  s->ops->setup = setup;
  s->ops->solve = solve;
  s->ops->lastflag = last_flag;
  s->ops->free = release;
  return s;
}

} // namespace syncopt::model::cvode
