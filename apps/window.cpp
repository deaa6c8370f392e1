// `syncopt window`: each gear's design window in the plane of two design variables
// (design/window.hpp): the zero-margin line of every condition, the feasible share of the plane,
// the case's design, the plane's fastest design and the nearest feasible one.

#include <iomanip>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "apps/commands.hpp"
#include "design/window.hpp"
#include "parallel/work_pool.hpp"
#include "report/window_figure.hpp"

namespace syncopt::apps {
namespace {

nlohmann::json marker_json(const std::optional<design::WindowMarker>& m, const design::DesignWindow& w) {
  if (!m) return nullptr;
  return {{w.x.info->case_key, m->at[0]}, {w.y.info->case_key, m->at[1]}, {"feasible", m->feasible}, {"time_s", number_or_null(m->time_s)}};
}

nlohmann::json window_json(const design::DesignWindow& w) {
  nlohmann::json boundaries = nlohmann::json::array();
  for (const design::WindowBoundary& b : w.boundaries) {
    nlohmann::json lines = nlohmann::json::array();
    for (const auto& line : b.lines) {
      nlohmann::json points = nlohmann::json::array();
      for (const design::PlanePoint& p : line) points.push_back({p[0], p[1]});
      lines.push_back(points);
    }
    boundaries.push_back({{"condition", b.condition}, {"simulated", b.simulated}, {"polylines", lines}});
  }
  auto axis = [](const design::BoundedVariable& v) {
    return nlohmann::json{{"key", v.info->case_key}, {"unit", v.unit()}, {"lower", v.lower}, {"upper", v.upper}, {"value", v.value}};
  };
  return {{"gear", w.gear},
          {"x", axis(w.x)},
          {"y", axis(w.y)},
          {"fine_grid", w.fine},
          {"coarse_grid", w.coarse},
          {"feasible_fraction", w.feasible_fraction},
          {"violated_everywhere", w.violated_everywhere},
          {"boundaries", boundaries},
          {"design", marker_json(w.design, w)},
          {"optimum", marker_json(w.optimum, w)},
          {"fix", marker_json(w.fix, w)}};
}

std::string point_text(const design::PlanePoint& p) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(2) << "(" << p[0] << ", " << p[1] << ")";
  return os.str();
}

std::string window_text(const design::DesignWindow& w) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(2);
  os << "gear " << w.gear << ": " << w.x.info->case_key << " " << w.x.lower << " .. " << w.x.upper << " x " << w.y.info->case_key << " "
     << w.y.lower << " .. " << w.y.upper << "; every condition holds on " << std::setprecision(1) << w.feasible_fraction * 100
     << " % of the plane\n";
  auto marker = [&](const char* what, const std::optional<design::WindowMarker>& m, const char* none) {
    os << "  " << std::left << std::setw(20) << what << std::right;
    if (!m) {
      os << none << "\n";
      return;
    }
    os << point_text(m->at) << "  " << (m->feasible ? "feasible" : "INFEASIBLE");
    if (m->time_s) os << ", " << std::setprecision(2) << *m->time_s * 1e3 << " ms";
    os << "\n";
  };
  marker("case design", w.design, "");
  marker("fastest in plane", w.optimum, "none found feasible");
  if (!w.design.feasible) marker("nearest feasible", w.fix, "none found in this plane");
  os << "  zero-margin lines (start and end of each):\n";
  for (const design::WindowBoundary& b : w.boundaries)
    for (const auto& line : b.lines)
      os << "    " << std::left << std::setw(34) << (b.condition + (b.simulated ? " (simulated)" : "")) << std::right << point_text(line.front())
         << " -> " << point_text(line.back()) << ", " << line.size() << " points\n";
  for (const std::string& name : w.violated_everywhere) os << "    " << name << ": violated over the whole plane\n";
  return os.str();
}

} // namespace

int run_window(const CommonOptions& options, const WindowCliOptions& o) {
  const cases::CaseSet set = load_cases(options);
  const auto gears = selected_gears(set, o.gear);
  const auto comma = o.vars.find(',');
  if (comma == std::string::npos) throw std::invalid_argument("--vars '" + o.vars + "': give two design variables, X,Y");
  const std::size_t x = design::design_variable_index(o.vars.substr(0, comma)), y = design::design_variable_index(o.vars.substr(comma + 1));
  if (x == y) throw std::invalid_argument("--vars '" + o.vars + "': the two design variables must differ");
  design::WindowOptions w;
  w.fine = o.fine;
  w.coarse = o.coarse;
  w.markers = o.markers;
  w.solver.max_evaluations = 200;
  // Gears one after another, each grid's simulations on every thread.
  w.threads = options.threads;
  std::vector<design::DesignWindow> windows;
  for (const model::Case* g : gears) {
    windows.push_back(design::design_window(*g, x, y, w));
    std::cerr << "window: gear " << g->gear.number << " done\n";
  }
  nlohmann::json list = nlohmann::json::array();
  for (const auto& win : windows) list.push_back(window_json(win));
  const nlohmann::json json = with_provenance({{"case", set.source}, {"windows", list}}, set);
  if (options.json) std::cout << json.dump(2) << "\n";
  else {
    std::cout << "window, case " << set.source << " (closed-form conditions on a " << o.fine << " x " << o.fine << " grid, simulated ones on "
              << o.coarse << " x " << o.coarse << ", each line's points bisected along the grid's edges)\n\n";
    for (const auto& win : windows) std::cout << window_text(win) << "\n";
  }
  if (!options.out_dir.empty()) {
    OutputFiles files(options.out_dir);
    files.add("window.json", json.dump(2) + "\n");
    for (const auto& win : windows)
      for (auto& f : report::window_figures(win)) files.add(f.name, std::move(f.content));
    say_written(files.commit(), options);
  }
  return kSuccess;
}

} // namespace syncopt::apps
