#include "model/cvode_integrator.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <cvodes/cvodes.h>
#include <sundials/sundials_context.h>

#include "model/cvode_dense.hpp"
#include "model/cvode_vector.hpp"

namespace syncopt::model {

struct CvodeIntegrator::Impl {
  SUNContext context = nullptr;
  void* cvode = nullptr;
  N_Vector y = nullptr;
  N_Vector abstol = nullptr;
  N_Vector weights = nullptr; // CVODE's error weights, read for the Jacobian's increments
  long jacobian_rhs = 0;      // right-hand sides of the current leg's difference Jacobians
  SUNMatrix matrix = nullptr;
  SUNLinearSolver solver = nullptr;
  OdeSystem* system = nullptr;
  int n = 0;
  int root_count = 0;
  bool initialised = false;
  IntegratorStats finished; // legs before the current one
  std::string* error = nullptr;

  static int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* data) {
    auto* self = static_cast<Impl*>(data);
    return self->system->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  }
  // The difference-quotient Jacobian of CVODE's dense default (cvLsDenseDQJac, the same
  // increments), written here because that one works only on SUNDIALS' own dense matrix.
  static int jacobian(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix jac, void* data, N_Vector tmp1, N_Vector,
                      N_Vector) {
    auto* self = static_cast<Impl*>(data);
    CVodeGetErrWeights(self->cvode, self->weights);
    sunrealtype h = 0;
    CVodeGetCurrentStep(self->cvode, &h);
    const double* w = N_VGetArrayPointer(self->weights);
    const double* f0 = N_VGetArrayPointer(fy);
    double* yd = N_VGetArrayPointer(y);
    double* ft = N_VGetArrayPointer(tmp1);
    const int n = self->n;
    const double fnorm = N_VWrmsNorm(fy, self->weights);
    const double min_inc = fnorm != 0 ? 1000.0 * std::abs(h) * DBL_EPSILON * n * fnorm : 1.0;
    const double srur = std::sqrt(DBL_EPSILON);
    for (int j = 0; j < n; ++j) {
      const double saved = yd[j];
      const double inc = std::max(srur * std::abs(saved), min_inc / w[j]);
      yd[j] = saved + inc;
      const int status = self->system->rhs(t, yd, ft);
      ++self->jacobian_rhs;
      yd[j] = saved;
      if (status != 0) return status;
      double* column = cvode::matrix_column(jac, j);
      const double inv = 1.0 / inc;
      for (int i = 0; i < n; ++i) column[i] = inv * ft[i] - inv * f0[i];
    }
    return 0;
  }
  static int roots(sunrealtype t, N_Vector y, sunrealtype* g, void* data) {
    auto* self = static_cast<Impl*>(data);
    return self->system->roots(t, N_VGetArrayPointer(y), g);
  }
  static void on_error(int code, const char* module, const char* function, char* message, void* data) {
    auto* self = static_cast<Impl*>(data);
    if (self->error)
      *self->error = std::string(module) + ":" + function + " (" + std::to_string(code) + "): " + message;
  }

  // Also when the constructor throws half-way (the handles made so far are freed with Impl).
  ~Impl() {
    CVodeFree(&cvode);
    SUNLinSolFree(solver);
    SUNMatDestroy(matrix);
    N_VDestroy(weights);
    N_VDestroy(abstol);
    N_VDestroy(y);
    SUNContext_Free(&context);
  }

  IntegratorStats leg() const {
    IntegratorStats s;
    if (!initialised) return s;
    long v = 0;
    CVodeGetNumSteps(cvode, &v), s.steps = v;
    CVodeGetNumRhsEvals(cvode, &v), s.rhs_evaluations = v;
    s.rhs_evaluations += jacobian_rhs;
    CVodeGetNumJacEvals(cvode, &v), s.jacobian_evaluations = v;
    CVodeGetNumGEvals(cvode, &v), s.root_evaluations = v;
    CVodeGetNumErrTestFails(cvode, &v), s.error_test_failures = v;
    CVodeGetNumNonlinSolvConvFails(cvode, &v), s.nonlinear_failures = v;
    return s;
  }
};

namespace {
// CVODE's name of a return flag; it hands out a malloc'd string, freed here.
std::string flag_name(int flag) {
  char* name = CVodeGetReturnFlagName(flag);
  std::string out = name ? name : std::to_string(flag);
  std::free(name);
  return out;
}

void check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(std::string("CVODE setup failed in ") + what + ": " + std::to_string(flag));
}
} // namespace

IntegratorStats& IntegratorStats::operator+=(const IntegratorStats& b) {
  steps += b.steps;
  rhs_evaluations += b.rhs_evaluations;
  jacobian_evaluations += b.jacobian_evaluations;
  root_evaluations += b.root_evaluations;
  error_test_failures += b.error_test_failures;
  nonlinear_failures += b.nonlinear_failures;
  reinitialisations += b.reinitialisations;
  return *this;
}

CvodeIntegrator::CvodeIntegrator(int n, double relative_tolerance, const std::vector<double>& absolute_tolerances,
                                 double max_step_s)
    : impl_(std::make_unique<Impl>()), y_(n, 0.0) {
  Impl& m = *impl_;
  m.n = n;
  m.error = &error_;
  check(SUNContext_Create(nullptr, &m.context), "SUNContext_Create");
  m.y = cvode::new_vector(n, m.context);
  m.abstol = cvode::new_vector(n, m.context);
  if (!m.y || !m.abstol) throw std::runtime_error("CVODE vector allocation failed");
  for (int i = 0; i < n; ++i) N_VGetArrayPointer(m.abstol)[i] = absolute_tolerances.at(i);
  m.cvode = CVodeCreate(CV_BDF, m.context);
  if (!m.cvode) throw std::runtime_error("CVodeCreate failed");
  check(CVodeInit(m.cvode, &Impl::rhs, 0.0, m.y), "CVodeInit");
  check(CVodeSetUserData(m.cvode, &m), "CVodeSetUserData");
  check(CVodeSetErrHandlerFn(m.cvode, &Impl::on_error, &m), "CVodeSetErrHandlerFn");
  check(CVodeSVtolerances(m.cvode, relative_tolerance, m.abstol), "CVodeSVtolerances");
  if (n < 1 || n > cvode::kMaxStates) throw std::invalid_argument("CvodeIntegrator: 1 to 16 states");
  m.weights = cvode::new_vector(n, m.context);
  m.matrix = cvode::new_matrix(n, m.context);
  m.solver = cvode::new_dense_solver(m.context);
  if (!m.weights || !m.matrix || !m.solver) throw std::runtime_error("CVODE linear algebra allocation failed");
  check(CVodeSetLinearSolver(m.cvode, m.solver, m.matrix), "CVodeSetLinearSolver");
  check(CVodeSetJacFn(m.cvode, &Impl::jacobian), "CVodeSetJacFn");
  check(CVodeSetMaxNumSteps(m.cvode, 100000), "CVodeSetMaxNumSteps");
  check(CVodeSetMaxStep(m.cvode, max_step_s), "CVodeSetMaxStep");
  check(CVodeSetNoInactiveRootWarn(m.cvode), "CVodeSetNoInactiveRootWarn");
}

CvodeIntegrator::~CvodeIntegrator() = default; // Impl frees the handles

void CvodeIntegrator::restart(OdeSystem& system, double t0, const double* y0, const std::vector<int>& directions) {
  Impl& m = *impl_;
  m.finished += m.leg();
  m.jacobian_rhs = 0;
  if (m.initialised) ++m.finished.reinitialisations;
  m.system = &system;
  error_.clear(); // a new leg: an earlier leg's message is not this one's
  double* y = N_VGetArrayPointer(m.y);
  for (int i = 0; i < m.n; ++i) y[i] = y_[i] = y0[i];
  t_ = t0;
  check(CVodeReInit(m.cvode, t0, m.y), "CVodeReInit");
  const int count = static_cast<int>(directions.size());
  if (count != m.root_count || !m.initialised) { // each mode has its own number of witnesses
    check(CVodeRootInit(m.cvode, count, &Impl::roots), "CVodeRootInit");
    m.root_count = count;
    fired_.assign(count, 0);
  }
  if (count > 0) {
    std::vector<int> dirs(directions);
    check(CVodeSetRootDirection(m.cvode, dirs.data()), "CVodeSetRootDirection");
  }
  m.initialised = true;
}

CvodeIntegrator::Status CvodeIntegrator::step(double t_stop) {
  Impl& m = *impl_;
  // Re-set on every call: 6.4 does not clear it reliably.
  if (const int set = CVodeSetStopTime(m.cvode, t_stop); set < 0) {
    error_ = std::string("CVodeSetStopTime(") + std::to_string(t_stop) + ") returned " + flag_name(set);
    return Status::Failure;
  }
  sunrealtype t_reached = t_;
  const int flag = CVode(m.cvode, t_stop, m.y, &t_reached, CV_ONE_STEP);
  t_ = t_reached;
  const double* y = N_VGetArrayPointer(m.y);
  for (int i = 0; i < m.n; ++i) y_[i] = y[i];
  if (flag == CV_ROOT_RETURN) {
    if (const int info = CVodeGetRootInfo(m.cvode, fired_.data()); info < 0) {
      error_ = std::string("CVodeGetRootInfo returned ") + flag_name(info);
      return Status::Failure;
    }
    return Status::Root;
  }
  if (flag == CV_TSTOP_RETURN) return Status::StopTime;
  if (flag < 0) {
    if (error_.empty()) error_ = std::string("CVode returned ") + flag_name(flag);
    return Status::Failure;
  }
  return Status::Step;
}

int CvodeIntegrator::size() const { return impl_->n; }

void CvodeIntegrator::interpolate(double t, double* y_out) const {
  N_Vector out = cvode::wrap_vector(impl_->n, y_out, impl_->context);
  const int flag = CVodeGetDky(impl_->cvode, t, 0, out);
  N_VDestroy(out);
  // Only a time outside the last step fails: the caller's bug, not the integration's.
  if (flag < 0) throw std::logic_error(std::string("CVodeGetDky at t = ") + std::to_string(t) + " returned " + flag_name(flag));
}

IntegratorStats CvodeIntegrator::stats() const {
  IntegratorStats s = impl_->finished;
  s += impl_->leg();
  return s;
}

void CvodeIntegrator::reset_stats() {
  // The current leg's counters cannot be zeroed in CVODE; restart() begins a new leg anyway.
  impl_->finished = {};
  IntegratorStats leg = impl_->leg();
  impl_->finished.steps = -leg.steps;
  impl_->finished.rhs_evaluations = -leg.rhs_evaluations;
  impl_->finished.jacobian_evaluations = -leg.jacobian_evaluations;
  impl_->finished.root_evaluations = -leg.root_evaluations;
  impl_->finished.error_test_failures = -leg.error_test_failures;
  impl_->finished.nonlinear_failures = -leg.nonlinear_failures;
}

} // namespace syncopt::model
