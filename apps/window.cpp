// `syncopt window`: each gear's design window in the plane of two design variables
// (design/window.hpp): the zero-margin line of every condition, the feasible share of the plane,
// the case's design, the plane's fastest design and the nearest feasible one.

#include <iomanip>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "syncopt/apps/commands.hpp"
#include "syncopt/commands/window.hpp"
#include "syncopt/apps/progress.hpp"
#include "syncopt/report/results_json.hpp"
#include "syncopt/design/window.hpp"
#include "syncopt/parallel/work_pool.hpp"
#include "syncopt/report/window_figure.hpp"

namespace syncopt::apps {
namespace {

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
  const auto comma = o.vars.find(',');
  if (comma == std::string::npos) throw common::InputError("", "--vars '" + o.vars + "': give two design variables, X,Y");
  commands::WindowOptions typed;
  if (o.gear != "all") typed.gear = std::stoi(o.gear);
  typed.x = o.vars.substr(0, comma);
  typed.y = o.vars.substr(comma + 1);
  typed.fine = o.fine;
  typed.coarse = o.coarse;
  typed.markers = o.markers;
  if (const std::optional<commands::OptionsError> p = typed.problem())
    throw common::InputError("", "--vars '" + o.vars + "': " + p->why()); // --fine and --coarse are checked by their flags
  std::optional<Progress> bar;
  const std::vector<design::DesignWindow> windows = commands::window(set, typed, counted_run(options, bar, "window", "gears")).windows;
  nlohmann::json list = nlohmann::json::array();
  for (const auto& win : windows) list.push_back(report::window_json(win));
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
