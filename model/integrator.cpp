#include "syncopt/model/integrator.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <arkode/arkode_arkstep.h>
#include <cvodes/cvodes.h>
#include <sundials/sundials_context.h>

#include "syncopt/model/cvode_dense.hpp"
#include "syncopt/model/cvode_vector.hpp"

namespace syncopt::model {

namespace {

using RhsFn = int (*)(sunrealtype, N_Vector, N_Vector, void*);
using JacobianFn = int (*)(sunrealtype, N_Vector, N_Vector, SUNMatrix, void*, N_Vector, N_Vector, N_Vector);
using RootFn = int (*)(sunrealtype, N_Vector, sunrealtype*, void*);
using ErrorFn = void (*)(int, const char*, const char*, char*, void*);

// The calls of one package. Most have the same signature in CVODE and ARKStep; the few that do
// not are wrapped here, so the integrator below has one code path for both.
struct Package {
  const char* name;
  void* (*create)(RhsFn rhs, N_Vector y, SUNContext context); // at t = 0
  int (*reinit)(void* mem, RhsFn rhs, sunrealtype t0, N_Vector y0);
  int (*set_user_data)(void*, void*);
  int (*set_error_handler)(void*, ErrorFn, void*);
  int (*set_tolerances)(void*, sunrealtype, N_Vector);
  int (*set_linear_solver)(void*, SUNLinearSolver, SUNMatrix);
  int (*set_jacobian)(void*, JacobianFn);
  int (*set_max_steps)(void*, long);
  int (*set_max_step)(void*, sunrealtype);
  int (*set_no_inactive_root_warning)(void*);
  int (*root_init)(void*, int, RootFn);
  int (*set_root_direction)(void*, int*);
  int (*set_stop_time)(void*, sunrealtype);
  int (*advance)(void*, sunrealtype, N_Vector, sunrealtype*, int);
  int (*root_info)(void*, int*);
  int (*dense_output)(void*, sunrealtype, int, N_Vector);
  int (*error_weights)(void*, N_Vector);
  int (*current_step)(void*, sunrealtype*);
  int (*steps)(void*, long*);
  int (*rhs_evaluations)(void*, long*);
  int (*jacobian_evaluations)(void*, long*);
  int (*root_evaluations)(void*, long*);
  int (*error_test_failures)(void*, long*);
  int (*nonlinear_failures)(void*, long*);
  void (*release)(void**);
  char* (*flag_name)(long);
  int one_step, root_return, stop_return;
};

const Package kCvode{
    "CVODE",
    [](RhsFn rhs, N_Vector y, SUNContext context) -> void* {
      void* mem = CVodeCreate(CV_BDF, context);
      if (mem && CVodeInit(mem, rhs, 0.0, y) < 0) CVodeFree(&mem);
      return mem;
    },
    [](void* mem, RhsFn, sunrealtype t0, N_Vector y0) { return CVodeReInit(mem, t0, y0); },
    CVodeSetUserData, CVodeSetErrHandlerFn, CVodeSVtolerances, CVodeSetLinearSolver, CVodeSetJacFn,
    CVodeSetMaxNumSteps, CVodeSetMaxStep, CVodeSetNoInactiveRootWarn, CVodeRootInit, CVodeSetRootDirection,
    CVodeSetStopTime, CVode, CVodeGetRootInfo, CVodeGetDky, CVodeGetErrWeights, CVodeGetCurrentStep,
    CVodeGetNumSteps, CVodeGetNumRhsEvals, CVodeGetNumJacEvals, CVodeGetNumGEvals, CVodeGetNumErrTestFails,
    CVodeGetNumNonlinSolvConvFails, CVodeFree, CVodeGetReturnFlagName, CV_ONE_STEP, CV_ROOT_RETURN, CV_TSTOP_RETURN};

// ARKStep with the whole right-hand side implicit (no explicit part).
const Package kArkode{
    "ARKODE",
    [](RhsFn rhs, N_Vector y, SUNContext context) { return ARKStepCreate(nullptr, rhs, 0.0, y, context); },
    [](void* mem, RhsFn rhs, sunrealtype t0, N_Vector y0) { return ARKStepReInit(mem, nullptr, rhs, t0, y0); },
    ARKStepSetUserData, ARKStepSetErrHandlerFn, ARKStepSVtolerances, ARKStepSetLinearSolver, ARKStepSetJacFn,
    ARKStepSetMaxNumSteps, ARKStepSetMaxStep, ARKStepSetNoInactiveRootWarn, ARKStepRootInit, ARKStepSetRootDirection,
    ARKStepSetStopTime, ARKStepEvolve, ARKStepGetRootInfo, ARKStepGetDky, ARKStepGetErrWeights, ARKStepGetCurrentStep,
    ARKStepGetNumSteps,
    [](void* mem, long* implicit) {
      long explicit_evaluations = 0;
      return ARKStepGetNumRhsEvals(mem, &explicit_evaluations, implicit);
    },
    ARKStepGetNumJacEvals, ARKStepGetNumGEvals, ARKStepGetNumErrTestFails, ARKStepGetNumNonlinSolvConvFails,
    ARKStepFree, ARKStepGetReturnFlagName, ARK_ONE_STEP, ARK_ROOT_RETURN, ARK_TSTOP_RETURN};

// ARKODE's table of each Runge-Kutta method (BDF has none).
ARKODE_DIRKTableID dirk_table(IntegrationMethod m) {
  switch (m) {
    case IntegrationMethod::Esdirk547: return ARKODE_ESDIRK547L2SA_7_4_5;
    case IntegrationMethod::Esdirk436: return ARKODE_ESDIRK436L2SA_6_3_4;
    case IntegrationMethod::Esdirk325: return ARKODE_ESDIRK325L2SA_5_2_3;
    case IntegrationMethod::Ark548: return ARKODE_ARK548L2SA_DIRK_8_4_5;
    case IntegrationMethod::Kvaerno745: return ARKODE_KVAERNO_7_4_5;
    case IntegrationMethod::Sdirk534: return ARKODE_SDIRK_5_3_4;
    case IntegrationMethod::Bdf: break;
  }
  return ARKODE_DIRK_NONE;
}

// The package's name of a return flag; it hands out a malloc'd string, freed here.
std::string flag_name(const Package& p, int flag) {
  char* name = p.flag_name(flag);
  std::string out = name ? name : std::to_string(flag);
  std::free(name);
  return out;
}

void check(const Package& p, int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(std::string(p.name) + " setup failed in " + what + ": " + std::to_string(flag));
}

} // namespace

struct Integrator::Impl {
  const Package* package = &kCvode;
  SUNContext context = nullptr;
  void* mem = nullptr;
  N_Vector y = nullptr;
  N_Vector abstol = nullptr;
  N_Vector weights = nullptr; // the package's error weights, read for the Jacobian's increments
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
    self->package->error_weights(self->mem, self->weights);
    sunrealtype h = 0;
    self->package->current_step(self->mem, &h);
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
    if (mem) package->release(&mem);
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
    const Package& p = *package;
    long v = 0;
    p.steps(mem, &v), s.steps = v;
    p.rhs_evaluations(mem, &v), s.rhs_evaluations = v + jacobian_rhs;
    p.jacobian_evaluations(mem, &v), s.jacobian_evaluations = v;
    p.root_evaluations(mem, &v), s.root_evaluations = v;
    p.error_test_failures(mem, &v), s.error_test_failures = v;
    p.nonlinear_failures(mem, &v), s.nonlinear_failures = v;
    return s;
  }
};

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

Integrator::Integrator(int n, IntegrationMethod method, double relative_tolerance,
                       const std::vector<double>& absolute_tolerances, double max_step_s)
    : impl_(std::make_unique<Impl>()), y_(n, 0.0) {
  Impl& m = *impl_;
  if (n < 1 || n > cvode::kMaxStates) throw std::invalid_argument("Integrator: 1 to 16 states");
  m.n = n;
  m.error = &error_;
  m.package = method == IntegrationMethod::Bdf ? &kCvode : &kArkode;
  const Package& p = *m.package;
  check(p, SUNContext_Create(nullptr, &m.context), "SUNContext_Create");
  m.y = cvode::new_vector(n, m.context);
  m.abstol = cvode::new_vector(n, m.context);
  m.weights = cvode::new_vector(n, m.context);
  m.matrix = cvode::new_matrix(n, m.context);
  m.solver = cvode::new_dense_solver(m.context);
  if (!m.y || !m.abstol || !m.weights || !m.matrix || !m.solver)
    throw std::runtime_error("SUNDIALS vector or matrix allocation failed");
  for (int i = 0; i < n; ++i) N_VGetArrayPointer(m.abstol)[i] = absolute_tolerances.at(i);
  m.mem = p.create(&Impl::rhs, m.y, m.context);
  if (!m.mem) throw std::runtime_error(std::string(p.name) + ": creating the integrator failed");
  if (method != IntegrationMethod::Bdf)
    check(p, ARKStepSetTableNum(m.mem, dirk_table(method), ARKODE_ERK_NONE), "ARKStepSetTableNum");
  check(p, p.set_user_data(m.mem, &m), "set_user_data");
  check(p, p.set_error_handler(m.mem, &Impl::on_error, &m), "set_error_handler");
  check(p, p.set_tolerances(m.mem, relative_tolerance, m.abstol), "set_tolerances");
  check(p, p.set_linear_solver(m.mem, m.solver, m.matrix), "set_linear_solver");
  check(p, p.set_jacobian(m.mem, &Impl::jacobian), "set_jacobian");
  check(p, p.set_max_steps(m.mem, 100000), "set_max_steps");
  check(p, p.set_max_step(m.mem, max_step_s), "set_max_step");
}

Integrator::~Integrator() = default; // Impl frees the handles

void Integrator::restart(OdeSystem& system, double t0, const double* y0, const std::vector<int>& directions) {
  Impl& m = *impl_;
  const Package& p = *m.package;
  m.finished += m.leg();
  m.jacobian_rhs = 0;
  if (m.initialised) ++m.finished.reinitialisations;
  m.system = &system;
  error_.clear(); // a new leg: an earlier leg's message is not this one's
  double* y = N_VGetArrayPointer(m.y);
  for (int i = 0; i < m.n; ++i) y[i] = y_[i] = y0[i];
  t_ = t0;
  check(p, p.reinit(m.mem, &Impl::rhs, t0, m.y), "reinit");
  const int count = static_cast<int>(directions.size());
  if (count != m.root_count || !m.initialised) { // each mode has its own number of witnesses
    check(p, p.root_init(m.mem, count, &Impl::roots), "root_init");
    if (count > 0) check(p, p.set_no_inactive_root_warning(m.mem), "set_no_inactive_root_warning"); // ARKODE: after root_init
    m.root_count = count;
    fired_.assign(count, 0);
  }
  if (count > 0) {
    std::vector<int> dirs(directions);
    check(p, p.set_root_direction(m.mem, dirs.data()), "set_root_direction");
  }
  m.initialised = true;
}

Integrator::Status Integrator::step(double t_stop) {
  Impl& m = *impl_;
  const Package& p = *m.package;
  // Re-set on every call: 6.4 does not clear it reliably.
  if (const int set = p.set_stop_time(m.mem, t_stop); set < 0) {
    error_ = std::string(p.name) + ": setting the stop time " + std::to_string(t_stop) + " returned " + flag_name(p, set);
    return Status::Failure;
  }
  sunrealtype t_reached = t_;
  const int flag = p.advance(m.mem, t_stop, m.y, &t_reached, p.one_step);
  t_ = t_reached;
  const double* y = N_VGetArrayPointer(m.y);
  for (int i = 0; i < m.n; ++i) y_[i] = y[i];
  if (flag == p.root_return) {
    if (const int info = p.root_info(m.mem, fired_.data()); info < 0) {
      error_ = std::string(p.name) + ": reading the roots returned " + flag_name(p, info);
      return Status::Failure;
    }
    return Status::Root;
  }
  if (flag == p.stop_return) return Status::StopTime;
  if (flag < 0) {
    if (error_.empty()) error_ = std::string(p.name) + " returned " + flag_name(p, flag);
    return Status::Failure;
  }
  return Status::Step;
}

int Integrator::size() const { return impl_->n; }

void Integrator::interpolate(double t, double* y_out) const {
  const Package& p = *impl_->package;
  N_Vector out = cvode::wrap_vector(impl_->n, y_out, impl_->context);
  const int flag = p.dense_output(impl_->mem, t, 0, out);
  N_VDestroy(out);
  // Only a time outside the last step fails: the caller's bug, not the integration's.
  if (flag < 0)
    throw std::logic_error(std::string(p.name) + ": dense output at t = " + std::to_string(t) + " returned " + flag_name(p, flag));
}

IntegratorStats Integrator::stats() const {
  IntegratorStats s = impl_->finished;
  s += impl_->leg();
  return s;
}

void Integrator::reset_stats() {
  // The current leg's counters cannot be zeroed in the package; restart() begins a new leg anyway.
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
