#include "syncopt/design/pareto.hpp"
#include "syncopt/common/input_error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace syncopt::design {
namespace {

// The design problem with the measure as a constraint (measure <= epsilon) or as the objective.
class EpsilonProblem final : public optim::Problem {
 public:
  enum class Mode { FastestOnly, MeasureBelowEpsilon, SmallestMeasure };

  EpsilonProblem(SynchroniserProblem& base, Measure measure, Mode mode, double epsilon, double scale, std::vector<double> start)
      : base_(base), measure_(measure), mode_(mode), epsilon_(epsilon), scale_(scale), start_(std::move(start)) {}

  std::vector<optim::Variable> variables() const override {
    std::vector<optim::Variable> v = base_.variables();
    for (std::size_t i = 0; i < v.size() && i < start_.size(); ++i) v[i].start = std::clamp(start_[i], v[i].lower, v[i].upper);
    return v;
  }
  std::vector<std::string> constraint_names() const override {
    std::vector<std::string> names = base_.constraint_names();
    if (mode_ == Mode::MeasureBelowEpsilon) names.push_back("epsilon_" + name_of(measure_));
    return names;
  }
  optim::PointValues evaluate(const std::vector<double>& x) override {
    const DesignEvaluation e = base_.evaluator().evaluate(base_.design(x));
    optim::PointValues v = base_.values_of(e, x);
    const double m = measure_of(e, measure_);
    if (mode_ == Mode::MeasureBelowEpsilon) v.constraints.push_back((epsilon_ - m) / scale_);
    if (mode_ == Mode::SmallestMeasure) v.objective = m / scale_;
    return v;
  }
  bool constraint_gradient(int i, const std::vector<double>& x, std::vector<double>& grad) override {
    const int own = static_cast<int>(base_.constraint_names().size());
    if (i < own) return base_.constraint_gradient(i, x, grad);
    if (measure_ != Measure::ConeDiameter) return false; // simulated measures: differences
    grad.assign(x.size(), 0.0);
    grad[model::index_of(model::DesignVariable::ConeRadius)] = -1.0 / scale_; // d (epsilon - D) / d D (mm)
    return true;
  }
  bool concurrent_evaluation() const override { return base_.concurrent_evaluation(); }

 private:
  SynchroniserProblem& base_;
  Measure measure_;
  Mode mode_;
  double epsilon_, scale_;
  std::vector<double> start_;
};

struct Solved {
  optim::SolveResult result;
  optim::Backend backend = optim::Backend::NLopt;
  bool have = false;
};

Solved solve_best(EpsilonProblem& p, const std::vector<optim::Backend>& backends, optim::SolverOptions options) {
  Solved best;
  for (const optim::Backend b : backends) {
    options.backend = b;
    optim::SolveResult r = optim::solve(p, options);
    if (!best.have || optim::better_than(r.feasible, r.values.objective, best.result.feasible, best.result.values.objective)) best = {std::move(r), b, true};
  }
  return best;
}

} // namespace

std::string measure_key(Measure m) {
  switch (m) {
    case Measure::FrictionWork: return "specific_friction_work_j_mm2";
    case Measure::PeakForce: return "peak_sleeve_force_n";
    case Measure::ConeDiameter: return std::string(model::info_of(model::DesignVariable::ConeRadius).name);
  }
  return "";
}

std::string measure_words(Measure m) {
  switch (m) {
    case Measure::FrictionWork: return "specific friction work, severe shift [J/mm^2]";
    case Measure::PeakForce: return "peak sleeve force, design shift [N]";
    case Measure::ConeDiameter: return "mean cone diameter [mm]";
  }
  return "";
}

double measure_of(const DesignEvaluation& e, Measure m) {
  switch (m) {
    case Measure::FrictionWork: {
      // The severe shift where the case lists one (shifts[1]), else the design shift.
      const constraints::ShiftEvidence& s = e.shifts.size() > 1 ? e.shifts[1] : e.shifts.front();
      return s.result.specific_friction_work_j_mm2;
    }
    case Measure::PeakForce: return e.shifts.front().result.peak_sleeve_force_n;
    case Measure::ConeDiameter: return 2e3 * e.design.cone.mean_radius_m;
  }
  return 0;
}

Front pareto_front(SynchroniserProblem& problem, Measure measure, int points, const std::vector<optim::Backend>& backends,
                   const optim::SolverOptions& options, const std::function<void(int, int)>& progress) {
  if (points < 2) throw common::InputError("points", "a front needs at least 2 points");
  Front front;
  front.measure = measure;
  std::vector<FrontPoint> candidates;
  const int total = points + 1; // the two ends, then the levels after the fastest
  int done = 0;
  auto solved = [&] {
    front.solves = ++done;
    if (progress) progress(done, total);
  };
  auto record = [&](const Solved& s, double epsilon) {
    FrontPoint p;
    p.x = s.result.x;
    p.design = problem.design(p.x);
    const DesignEvaluation e = problem.evaluator().evaluate(p.design);
    p.objective_s = e.objective_s;
    p.measure = measure_of(e, measure);
    p.epsilon = epsilon;
    p.backend = s.backend;
    p.status = s.result.status;
    p.feasible = s.result.feasible && problem.evaluator().recheck(e).feasible;
    candidates.push_back(p);
    return p;
  };
  constexpr double kNone = std::numeric_limits<double>::infinity();
  // Cancelled (options.cancel): the points solved so far make the front, marked interrupted.
  double scale = 1e-12; // of the measure: the fastest end's
  try {
    // The fastest end, then the smallest measure.
    EpsilonProblem fastest(problem, measure, EpsilonProblem::Mode::FastestOnly, kNone, 1.0, problem.start());
    const FrontPoint fast = record(solve_best(fastest, backends, options), kNone);
    solved();
    scale = std::max(std::abs(fast.measure), 1e-12);
    EpsilonProblem smallest(problem, measure, EpsilonProblem::Mode::SmallestMeasure, 0, scale, fast.x);
    const Solved small_solved = solve_best(smallest, backends, options);
    solved();
    const double m_min = measure_of(problem.evaluator().evaluate(problem.design(small_solved.result.x)), measure);
    // Levels between, each warm-started from its neighbour; the last one is the smallest measure.
    std::vector<double> x = fast.x;
    for (int k = 1; k < points; ++k) {
      const double epsilon = fast.measure - (fast.measure - m_min) * k / (points - 1);
      EpsilonProblem level(problem, measure, EpsilonProblem::Mode::MeasureBelowEpsilon, epsilon, scale,
                           k == points - 1 ? small_solved.result.x : x);
      const FrontPoint p = record(solve_best(level, backends, options), epsilon);
      solved();
      if (p.feasible) x = p.x;
    }
  } catch (const parallel::Cancelled&) {
    front.interrupted = true;
  }
  // Non-dominated feasible points, fastest first: each must lower the measure.
  std::stable_sort(candidates.begin(), candidates.end(), [](const FrontPoint& a, const FrontPoint& b) { return a.objective_s < b.objective_s; });
  for (const FrontPoint& p : candidates) {
    // A point must lower the measure by more than the solvers' noise (1e-4 of the fastest end's).
    const double tolerance = 1e-4 * scale;
    if (p.feasible && (front.points.empty() || p.measure < front.points.back().measure - tolerance)) front.points.push_back(p);
    else ++front.dominated;
  }
  // The knee: farthest from the line through the two ends, both axes normalised to the front.
  if (front.points.size() >= 3) {
    const FrontPoint &a = front.points.front(), &b = front.points.back();
    const double dt = b.objective_s - a.objective_s, dm = a.measure - b.measure;
    double best = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 1; i + 1 < front.points.size(); ++i) {
      const double u = (front.points[i].objective_s - a.objective_s) / dt, v = (a.measure - front.points[i].measure) / dm;
      const double distance = (v - u) / std::sqrt(2.0); // above the line u = v: more measure saved than time lost
      if (distance > best) best = distance, front.knee = static_cast<int>(i);
    }
  } else if (!front.points.empty()) {
    front.knee = 0;
  }
  return front;
}

bool has_trade_off(const Front& f, double relative_noise) {
  if (f.points.size() < 2) return false;
  auto spread = [&](auto value) {
    double lo = value(f.points.front()), hi = lo;
    for (const FrontPoint& p : f.points) lo = std::min(lo, value(p)), hi = std::max(hi, value(p));
    return hi - lo > relative_noise * std::max(std::abs(lo), std::abs(hi));
  };
  return spread([](const FrontPoint& p) { return p.objective_s; }) && spread([](const FrontPoint& p) { return p.measure; });
}

} // namespace syncopt::design
