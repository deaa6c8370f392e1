#include "optim/recorder.hpp"

#include <algorithm>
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

PointValues Recorder::at(const double* u) {
  for (auto it = cache_.rbegin(); it != cache_.rend(); ++it)
    if (std::equal(it->u.begin(), it->u.end(), u)) return it->values;
  const std::vector<double> x = unscale(u);
  PointValues v = problem_.evaluate(x);
  if (v.ok) {
    bool finite = std::isfinite(v.objective) && static_cast<int>(v.constraints.size()) == m();
    for (double c : v.constraints) finite = finite && std::isfinite(c);
    if (!finite) {
      v.ok = false;
      v.error = "non-finite objective or constraint";
    }
  }
  record_.push_back({start_, x, v, feasible(v)});
  if (cache_.size() == kCacheSize) cache_.erase(cache_.begin());
  cache_.push_back({std::vector<double>(u, u + n()), v});
  return cache_.back().values;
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
}

} // namespace syncopt::optim
