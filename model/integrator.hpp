#pragma once
// The one adapter to SUNDIALS 6.4: CVODE(S)'s BDF and ARKODE's ARKStep with a diagonally implicit
// Runge-Kutta table, each with Newton iteration, this adapter's dense direct solver and root
// finding. cvode_vector.* and cvode_dense.* are its vector and matrix, private to it.
// No other file outside the adapter includes a SUNDIALS header. Callbacks never throw into C: the system returns
// a status code, as SUNDIALS expects.

#include <memory>
#include <string>
#include <vector>

#include "syncopt/model/parameters.hpp"

namespace syncopt::model {

/// An ODE with root functions, as the integrator sees it.
class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  /// ydot = f(t, y). Return 0 on success, >0 for a recoverable failure (smaller step), <0 fatal.
  virtual int rhs(double t, const double* y, double* ydot) = 0;
  /// g_i(t, y) for every root slot; an unused slot returns a constant non-zero value.
  virtual int roots(double t, const double* y, double* g) = 0;
};

/// Counters summed over every leg (a restart resets the package's own).
struct IntegratorStats {
  long steps = 0;
  long rhs_evaluations = 0;  ///< including those for the finite-difference Jacobian
  long jacobian_evaluations = 0;
  long root_evaluations = 0;
  long error_test_failures = 0;
  long nonlinear_failures = 0;
  long reinitialisations = 0;

  IntegratorStats& operator+=(const IntegratorStats& b);
};

class Integrator {
 public:
  /// n states (at most 16), the method, relative tolerance and one absolute tolerance per state.
  Integrator(int n, IntegrationMethod method, double relative_tolerance, const std::vector<double>& absolute_tolerances,
             double max_step_s);
  ~Integrator();
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;

  /// Starts (or restarts after an event) from y0 at t0 with one root slot per entry of
  /// `directions`, each slot's crossing direction (+1 rising, -1 falling, 0 both).
  void restart(OdeSystem& system, double t0, const double* y0, const std::vector<int>& directions);

  enum class Status { Step, Root, StopTime, Failure };
  /// One internal step, never past t_stop. On Root, root_slots() says which slots fired.
  Status step(double t_stop);

  int size() const;
  double t() const { return t_; }
  const double* y() const { return y_.data(); }
  /// The solution at t in the last step (dense output).
  void interpolate(double t, double* y_out) const;
  const std::vector<int>& root_slots() const { return fired_; }
  std::string last_error() const { return error_; }
  IntegratorStats stats() const; ///< totals since the last reset_stats(), including the current leg
  void reset_stats();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double t_ = 0;
  std::vector<double> y_;
  std::vector<int> fired_;
  std::string error_;
};

} // namespace syncopt::model
