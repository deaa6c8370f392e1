#include "syncopt/optim/recorder.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

#include "syncopt/optim/evaluation_log.hpp"
#include "syncopt/parallel/threads.hpp"

namespace syncopt::optim {

Recorder::Recorder(Problem& p, const SolverOptions& o)
    : problem_(p), options_(o), vars_(p.variables()), names_(p.constraint_names()),
      cache_capacity_(std::max(kCacheSize, vars_.size() + 2)) {}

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

bool Recorder::cached(const double* u, PointValues* v) const {
  for (auto it = cache_.rbegin(); it != cache_.rend(); ++it)
    if (std::equal(it->u.begin(), it->u.end(), u)) return *v = it->values, true;
  return false;
}

PointValues Recorder::computed(const double* u) const {
  if (options_.cancel) options_.cancel->throw_if_cancelled(); // between evaluations, never inside one
  const std::vector<double> x = unscale(u);
  if (options_.replay)
    if (const PointValues* recorded = options_.replay->find(x)) return *recorded;
  PointValues v = problem_.evaluate(x);
  if (v.ok) {
    bool finite = std::isfinite(v.objective) && static_cast<int>(v.constraints.size()) == m();
    for (double c : v.constraints) finite = finite && std::isfinite(c);
    if (!finite) {
      v.ok = false;
      v.error = "non-finite objective or constraint";
    }
  }
  return v;
}

PointValues Recorder::remember(const double* u, PointValues v) {
  record_.push_back({start_, unscale(u), v, feasible(v)});
  if (record_.back().feasible && !(v.objective >= best_feasible_)) best_feasible_ = v.objective;
  if (options_.recorded) options_.recorded(record_.back());
  if (options_.progress) options_.progress(static_cast<int>(record_.size()), best_feasible_);
  if (cache_.size() >= cache_capacity_) cache_.erase(cache_.begin());
  cache_.push_back({std::vector<double>(u, u + n()), std::move(v)});
  return cache_.back().values;
}

PointValues Recorder::at(const double* u) {
  PointValues v;
  if (cached(u, &v)) return v;
  return remember(u, computed(u));
}

std::vector<PointValues> Recorder::at_all(const std::vector<std::vector<double>>& points) {
  std::vector<PointValues> out(points.size());
  std::vector<std::size_t> missing;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!cached(points[i].data(), &out[i])) missing.push_back(i);
  const std::size_t workers = std::min<std::size_t>(missing.size(), static_cast<std::size_t>(std::max(1, options_.threads)));
  if (workers > 1 && problem_.concurrent_evaluation()) {
    std::vector<PointValues> fresh(missing.size());
    std::vector<std::exception_ptr> errors(missing.size());
    std::atomic<std::size_t> next{0};
    auto work = [&] {
      for (std::size_t k = next++; k < missing.size(); k = next++) {
        try {
          fresh[k] = computed(points[missing[k]].data());
        } catch (...) {
          errors[k] = std::current_exception();
        }
      }
    };
    parallel::run_workers(workers - 1, work);
    for (const auto& e : errors)
      if (e) std::rethrow_exception(e);
    // Recorded in the points' order, so the record is the same for any thread count.
    for (std::size_t k = 0; k < missing.size(); ++k) out[missing[k]] = remember(points[missing[k]].data(), std::move(fresh[k]));
    return out;
  }
  for (std::size_t i : missing) out[i] = at(points[i].data()); // a later point may repeat an earlier one
  return out;
}

std::vector<std::vector<double>> Recorder::difference_points(const double* u, std::vector<double>& steps) const {
  std::vector<std::vector<double>> points(n(), std::vector<double>(u, u + n()));
  steps.assign(n(), 0.0);
  for (int i = 0; i < n(); ++i) {
    // Step inwards at the upper bound so the point stays in the box.
    steps[i] = u[i] + options_.finite_difference_step > 1.0 ? -options_.finite_difference_step : options_.finite_difference_step;
    points[i][i] += steps[i];
  }
  return points;
}

void Recorder::objective_gradient(const double* u, double* grad) {
  const double f0 = at(u).objective;
  std::vector<double> steps;
  const std::vector<PointValues> values = at_all(difference_points(u, steps));
  for (int i = 0; i < n(); ++i) grad[i] = (values[i].objective - f0) / steps[i];
}

void Recorder::constraint_gradient(int k, const double* u, double* grad) {
  std::vector<double> g;
  const std::vector<double> x = unscale(u);
  if (problem_.constraint_gradient(k, x, g)) {
    for (int i = 0; i < n(); ++i) grad[i] = g[i] * (vars_[i].upper - vars_[i].lower);
    return;
  }
  const double c0 = at(u).constraints.at(k);
  std::vector<double> steps;
  const std::vector<PointValues> values = at_all(difference_points(u, steps));
  for (int i = 0; i < n(); ++i) grad[i] = (values[i].constraints.at(k) - c0) / steps[i];
}

} // namespace syncopt::optim
