#include "syncopt/design/window.hpp"
#include "syncopt/common/input_error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "syncopt/constraints/registry.hpp"
#include "syncopt/design/evaluation.hpp"
#include "syncopt/design/nearest_fix.hpp"
#include "syncopt/parallel/work_pool.hpp"

namespace syncopt::design {
namespace {

struct Condition {
  std::string name;
  bool simulated = false;
};

// The optimiser's conditions (a variable's own bounds are the plane's edges), then the engagement.
std::vector<Condition> conditions_of(const model::Case& c) {
  std::vector<Condition> out;
  for (const constraints::ConstraintSpec* s : constraints::constraints_for(c)) {
    if (!s->terms) out.push_back({std::string(s->name), s->simulated()});
    for (std::string_view t : s->term_names) out.push_back({std::string(s->name) + " (" + std::string(t) + ")", s->simulated()});
  }
  out.push_back({"engagement", true});
  return out;
}

// One plane: the case with two variables moved; margins of the closed-form or the simulated
// conditions (the others NaN), in conditions()'s order.
class Plane {
 public:
  Plane(const model::Case& c, std::size_t x, std::size_t y, int alignments)
      : base_(c), x_(x), y_(y), problem_(c, c.cone.count, Objective::Design, alignments), variables_(geometry_variables(c)), conditions_(conditions_of(c)) {
    for (const BoundedVariable& v : variables_) values_.push_back(v.value);
  }
  const std::vector<Condition>& conditions() const { return conditions_; }
  model::Case design(PlanePoint p) const {
    std::vector<double> v = values_;
    v[x_] = p[0], v[y_] = p[1];
    return with_geometry(base_, v);
  }
  std::vector<double> margins(PlanePoint p, bool simulated) const {
    const model::Case d = design(p);
    std::vector<double> out(conditions().size(), std::numeric_limits<double>::quiet_NaN());
    std::vector<constraints::ShiftEvidence> shifts;
    std::optional<DesignEvaluation> e;
    if (simulated) {
      e = problem_.evaluator().evaluate(d);
      shifts = e->shifts;
    }
    const auto results = constraints::optimiser_conditions({d, problem_.evaluator().drag_map(), shifts});
    for (std::size_t k = 0; k < results.size(); ++k)
      if (conditions()[k].simulated == simulated) out[k] = results[k].margin;
    if (simulated) {
      double engagement = std::numeric_limits<double>::infinity();
      for (const PointResult& r : e->points) engagement = std::min(engagement, r.margin());
      out.back() = engagement;
    }
    return out;
  }
  WindowMarker marker(PlanePoint p) const {
    const DesignEvaluator& evaluator = problem_.evaluator();
    const constraints::GearAssessment a = evaluator.recheck(evaluator.evaluate(design(p)));
    return {p, a.feasible, a.engagement_time_s};
  }
  const std::vector<BoundedVariable>& variables() const { return variables_; }
  /// The design problem of the case (its evaluator is the plane's), for the markers' searches.
  SynchroniserProblem& problem() { return problem_; }

 private:
  model::Case base_;
  std::size_t x_, y_;
  SynchroniserProblem problem_;
  std::vector<BoundedVariable> variables_;
  std::vector<Condition> conditions_;
  std::vector<double> values_;
};

// A square grid of n x n points over the plane's bounds, and a margin per point.
struct Grid {
  int n = 0;
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  PlanePoint at(int i, int j) const { return {x0 + (x1 - x0) * i / (n - 1), y0 + (y1 - y0) * j / (n - 1)}; }
};

bool inside(double m) { return m >= 0; }

// The zero lines of one margin over the grid (marching squares), each crossing found by
// bisection along its edge with `margin` and placed by linear interpolation in the last bracket.
template <class Margin>
std::vector<std::vector<PlanePoint>> zero_lines(const Grid& g, const std::vector<double>& values, int bisections, int threads,
                                                 const Margin& margin) {
  const int n = g.n;
  auto value = [&](int i, int j) { return values[static_cast<std::size_t>(j * n + i)]; };
  const int horizontal = (n - 1) * n;
  // Edges: horizontal h(i, j) from (i, j) to (i + 1, j), then vertical v(i, j) from (i, j) to (i, j + 1).
  auto ends = [&](int id) {
    if (id < horizontal) return std::array<int, 4>{id % (n - 1), id / (n - 1), id % (n - 1) + 1, id / (n - 1)};
    const int k = id - horizontal;
    return std::array<int, 4>{k % n, k / n, k % n, k / n + 1};
  };
  std::vector<int> crossing_edges;
  for (int id = 0; id < horizontal + n * (n - 1); ++id) {
    const auto e = ends(id);
    const double a = value(e[0], e[1]), b = value(e[2], e[3]);
    if (std::isfinite(a) && std::isfinite(b) && inside(a) != inside(b)) crossing_edges.push_back(id);
  }
  std::map<int, PlanePoint> point;
  std::vector<PlanePoint> located(crossing_edges.size());
  parallel::run_parallel(crossing_edges.size(), threads, [&](std::size_t k) {
    const auto e = ends(crossing_edges[k]);
    PlanePoint a = g.at(e[0], e[1]), b = g.at(e[2], e[3]);
    double fa = value(e[0], e[1]), fb = value(e[2], e[3]);
    for (int s = 0; s < bisections; ++s) {
      const PlanePoint mid = {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])};
      const double fm = margin(mid);
      if (!std::isfinite(fm)) break;
      if (inside(fm) == inside(fa)) a = mid, fa = fm;
      else b = mid, fb = fm;
    }
    const double t = (fa - fb) != 0 ? std::clamp(fa / (fa - fb), 0.0, 1.0) : 0.5;
    located[k] = {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])};
  });
  for (std::size_t k = 0; k < crossing_edges.size(); ++k) point[crossing_edges[k]] = located[k];

  // Segments per cell, as pairs of edges.
  std::vector<std::array<int, 2>> segments;
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const int bottom = j * (n - 1) + i, top = (j + 1) * (n - 1) + i;
      const int left = horizontal + j * n + i, right = horizontal + j * n + i + 1;
      std::vector<int> cut;
      for (int id : {bottom, right, top, left})
        if (point.count(id)) cut.push_back(id);
      if (cut.size() == 2) segments.push_back({cut[0], cut[1]});
      if (cut.size() == 4) { // a saddle: the corners on the centre's side are joined
        const double centre = 0.25 * (value(i, j) + value(i + 1, j) + value(i + 1, j + 1) + value(i, j + 1));
        if (inside(centre) == inside(value(i, j))) segments.push_back({bottom, right}), segments.push_back({top, left});
        else segments.push_back({left, bottom}), segments.push_back({right, top});
      }
    }
  // Chained: open lines from an end on the plane's edge first, then closed loops.
  std::map<int, std::vector<std::size_t>> at_edge;
  for (std::size_t s = 0; s < segments.size(); ++s)
    for (int id : segments[s]) at_edge[id].push_back(s);
  std::vector<bool> used(segments.size(), false);
  std::vector<std::vector<PlanePoint>> lines;
  auto walk = [&](int start_edge, std::size_t first) {
    std::vector<PlanePoint> line = {point[start_edge]};
    int edge = start_edge;
    std::size_t s = first;
    while (!used[s]) {
      used[s] = true;
      edge = segments[s][0] == edge ? segments[s][1] : segments[s][0];
      line.push_back(point[edge]);
      const auto& next = at_edge[edge];
      const auto it = std::find_if(next.begin(), next.end(), [&](std::size_t t) { return !used[t]; });
      if (it == next.end()) break;
      s = *it;
    }
    lines.push_back(std::move(line));
  };
  for (const auto& [edge, list] : at_edge)
    if (list.size() == 1 && !used[list[0]]) walk(edge, list[0]);
  for (std::size_t s = 0; s < segments.size(); ++s)
    if (!used[s]) walk(segments[s][0], s);
  return lines;
}

double bilinear(const Grid& g, const std::vector<double>& values, std::size_t k, std::size_t stride, PlanePoint p) {
  const double u = (p[0] - g.x0) / (g.x1 - g.x0) * (g.n - 1), v = (p[1] - g.y0) / (g.y1 - g.y0) * (g.n - 1);
  const int i = std::clamp(static_cast<int>(std::floor(u)), 0, g.n - 2), j = std::clamp(static_cast<int>(std::floor(v)), 0, g.n - 2);
  const double s = u - i, t = v - j;
  auto at = [&](int a, int b) { return values[static_cast<std::size_t>(b * g.n + a) * stride + k]; };
  return (1 - s) * (1 - t) * at(i, j) + s * (1 - t) * at(i + 1, j) + (1 - s) * t * at(i, j + 1) + s * t * at(i + 1, j + 1);
}

} // namespace

std::size_t design_variable_index(const std::string& key_or_name) {
  std::string accepted;
  const auto& table = model::design_variables();
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (table[i].case_key == key_or_name || table[i].name == key_or_name) return i;
    accepted += (i ? ", " : "") + std::string(table[i].case_key);
  }
  throw common::InputError("vars", "'" + key_or_name + "' is not a design variable; accepted: " + accepted);
}

std::vector<std::pair<std::string, double>> window_margins(const model::Case& c, std::size_t x, std::size_t y, PlanePoint at,
                                                           int alignments) {
  const Plane plane(c, x, y, alignments);
  const std::vector<double> closed = plane.margins(at, false), simulated = plane.margins(at, true);
  std::vector<std::pair<std::string, double>> out;
  for (std::size_t k = 0; k < plane.conditions().size(); ++k)
    out.emplace_back(plane.conditions()[k].name, plane.conditions()[k].simulated ? simulated[k] : closed[k]);
  return out;
}

DesignWindow design_window(const model::Case& c, std::size_t x, std::size_t y, const WindowOptions& o) {
  if (x == y || x >= static_cast<std::size_t>(kGeometryVariables) || y >= static_cast<std::size_t>(kGeometryVariables))
    throw common::InputError("vars", "a design window needs two different design variables");
  if (o.fine < 3 || o.coarse < 3) throw common::InputError("", "a design window's grids need at least 3 points a side");
  Plane plane(c, x, y, o.alignments);
  DesignWindow w;
  w.gear = c.gear.number;
  w.x = plane.variables()[x];
  w.y = plane.variables()[y];
  w.fine = o.fine;
  w.coarse = o.coarse;
  const std::size_t m = plane.conditions().size();
  auto grid_values = [&](const Grid& g, bool simulated) {
    std::vector<double> values(static_cast<std::size_t>(g.n * g.n) * m);
    parallel::run_parallel(static_cast<std::size_t>(g.n * g.n), simulated ? o.threads : 1, [&](std::size_t p) {
      const std::vector<double> v = plane.margins(g.at(static_cast<int>(p) % g.n, static_cast<int>(p) / g.n), simulated);
      std::copy(v.begin(), v.end(), values.begin() + static_cast<std::ptrdiff_t>(p * m));
    });
    return values;
  };
  const Grid fine{o.fine, w.x.lower, w.x.upper, w.y.lower, w.y.upper}, coarse{o.coarse, w.x.lower, w.x.upper, w.y.lower, w.y.upper};
  const std::vector<double> fine_values = grid_values(fine, false), coarse_values = grid_values(coarse, true);

  for (std::size_t k = 0; k < m; ++k) {
    const bool simulated = plane.conditions()[k].simulated;
    const Grid& g = simulated ? coarse : fine;
    const std::vector<double>& all = simulated ? coarse_values : fine_values;
    std::vector<double> values;
    for (std::size_t p = 0; p < static_cast<std::size_t>(g.n * g.n); ++p) values.push_back(all[p * m + k]);
    if (std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v) && v < 0; })) {
      w.violated_everywhere.push_back(plane.conditions()[k].name);
      continue;
    }
    auto margin = [&](PlanePoint p) { return plane.margins(p, simulated)[k]; };
    WindowBoundary b{plane.conditions()[k].name, simulated,
                     zero_lines(g, values, simulated ? o.coarse_bisections : o.fine_bisections, simulated ? o.threads : 1, margin)};
    if (!b.lines.empty()) w.boundaries.push_back(std::move(b));
  }

  // Where every condition holds, on the fine grid.
  w.feasible.assign(static_cast<std::size_t>(o.fine * o.fine), 0);
  int count = 0;
  for (int j = 0; j < o.fine; ++j)
    for (int i = 0; i < o.fine; ++i) {
      const std::size_t p = static_cast<std::size_t>(j * o.fine + i);
      bool ok = true;
      for (std::size_t k = 0; k < m && ok; ++k) {
        const double v = plane.conditions()[k].simulated ? bilinear(coarse, coarse_values, k, m, fine.at(i, j)) : fine_values[p * m + k];
        ok = !std::isfinite(v) || inside(v);
      }
      w.feasible[p] = ok;
      count += ok;
    }
  w.feasible_fraction = static_cast<double>(count) / (o.fine * o.fine);

  w.design = plane.marker({w.x.value, w.y.value});
  if (o.markers) {
    auto search = [&](bool nearest) -> std::optional<WindowMarker> {
      const std::vector<double> v = solve_over(plane.problem(), {x, y}, nearest, o.solver);
      WindowMarker marker = plane.marker({v[x], v[y]});
      if (!marker.feasible) return std::nullopt;
      return marker;
    };
    w.optimum = search(false);
    if (!w.design.feasible) w.fix = search(true);
  }
  return w;
}

} // namespace syncopt::design
