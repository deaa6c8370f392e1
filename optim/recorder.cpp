#include "optim/recorder.hpp"

#include <cmath>

namespace syncopt::optim {

Recorder::Recorder(Problem& p, const SolverOptions& o)
    : problem_(p), options_(o), vars_(p.variables()), names_(p.constraint_names()) {}

std::vector<double> Recorder::unscale(const double* u) const {
  std::vector<double> x(vars_.size());
  for (size_t i = 0; i < vars_.size(); ++i) x[i] = vars_[i].lower + u[i] * (vars_[i].upper - vars_[i].lower);
  return x;
}

std::vector<double> Recorder::scale(const std::vector<double>& x) const {
  std::vector<double> u(vars_.size());
  for (size_t i = 0; i < vars_.size(); ++i) u[i] = (x[i] - vars_[i].lower) / (vars_[i].upper - vars_[i].lower);
  return u;
}

bool Recorder::feasible(const PointValues& v) const {
  if (!v.ok) return false;
  for (double c : v.constraints)
    if (!(c >= -options_.feasibility_tolerance)) return false;
  return true;
}

const PointValues& Recorder::at(const double* u) {
  if (has_last_) {
    bool same = true;
    for (int i = 0; i < n() && same; ++i) same = last_u_[i] == u[i];
    if (same) return last_;
  }
  last_u_.assign(u, u + n());
  const std::vector<double> x = unscale(u);
  last_ = problem_.evaluate(x);
  if (last_.ok) {
    bool finite = std::isfinite(last_.objective) && static_cast<int>(last_.constraints.size()) == m();
    for (double c : last_.constraints) finite = finite && std::isfinite(c);
    if (!finite) {
      last_.ok = false;
      last_.error = "non-finite objective or constraint";
    }
  }
  has_last_ = true;
  record_.push_back({start_, x, last_, feasible(last_)});
  return last_;
}

void Recorder::objective_gradient(const double* u, double* grad) {
  const double f0 = at(u).objective;
  std::vector<double> w(u, u + n());
  for (int i = 0; i < n(); ++i) {
    // Step inwards at the upper bound so the point stays in the box.
    const double h = w[i] + options_.finite_difference_step > 1.0 ? -options_.finite_difference_step : options_.finite_difference_step;
    w[i] += h;
    grad[i] = (at(w.data()).objective - f0) / h;
    w[i] = u[i];
  }
  at(u); // leave the cache at u
}

void Recorder::constraint_gradient(int k, const double* u, double* grad) {
  std::vector<double> g;
  const std::vector<double> x = unscale(u);
  if (problem_.constraint_gradient(k, x, g)) {
    for (int i = 0; i < n(); ++i) grad[i] = g[i] * (vars_[i].upper - vars_[i].lower);
    return;
  }
  const double c0 = at(u).constraints.at(k);
  std::vector<double> w(u, u + n());
  for (int i = 0; i < n(); ++i) {
    const double h = w[i] + options_.finite_difference_step > 1.0 ? -options_.finite_difference_step : options_.finite_difference_step;
    w[i] += h;
    grad[i] = (at(w.data()).constraints.at(k) - c0) / h;
    w[i] = u[i];
  }
  at(u);
}

} // namespace syncopt::optim
