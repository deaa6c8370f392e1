#pragma once
// The design window of one gear (issue 22, item 4; model.md (M32)): the plane of two design
// variables over their bounds, the others held at the case's values, with each condition's
// zero-margin line, the region where every condition holds, and the case's design, the fastest
// design of the plane and (for a failing design) the nearest feasible one marked. Conditions that
// need the design alone (or its drag map) are evaluated on a fine grid, those that need simulated
// engagements on a coarse one; every line's points are located by bisection along the grid's edges.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "syncopt/design/variables.hpp"
#include "syncopt/optim/solve.hpp"

namespace syncopt::design {

using PlanePoint = std::array<double, 2>; ///< (x, y) in the two variables' units

struct WindowBoundary {
  std::string condition;   ///< "blocking", "geometry (radius_ratio_max)", "engagement", "thermal"
  bool simulated = false;  ///< from the coarse grid
  std::vector<std::vector<PlanePoint>> lines; ///< each a polyline of zero margin
};

struct WindowMarker {
  PlanePoint at{};
  bool feasible = false;            ///< `check`'s verdict there (the re-check: tooth alignments, bands)
  std::optional<double> time_s;     ///< the design shift's engagement time, if it engaged
};

struct DesignWindow {
  int gear = 0;
  BoundedVariable x, y;
  int fine = 0, coarse = 0;         ///< grid points per side
  std::vector<WindowBoundary> boundaries; ///< the conditions with a zero line in the plane
  std::vector<std::string> violated_everywhere; ///< conditions negative over the whole plane
  /// Every condition holding, on the fine grid (row-major, y outer); simulated margins
  /// interpolated bilinearly from the coarse grid.
  std::vector<unsigned char> feasible;
  double feasible_fraction = 0;     ///< of the fine grid's points
  WindowMarker design;
  std::optional<WindowMarker> optimum; ///< the fastest feasible design the plane's search found
  std::optional<WindowMarker> fix;     ///< the nearest feasible design of the plane (failing design only)
  std::optional<WindowMarker> compared; ///< another design compared with this one (check --compare's B), its own verdict
  std::string compared_label;          ///< its legend, "B"
  std::string design_label = "case design"; ///< the design marker's legend ("A" on a comparison)
  double x_at(int i) const { return x.lower + (x.upper - x.lower) * i / (fine - 1); }
  double y_at(int j) const { return y.lower + (y.upper - y.lower) * j / (fine - 1); }
};

struct WindowOptions {
  int fine = 81;          ///< closed-form grid per side
  int coarse = 11;        ///< simulated grid per side
  int fine_bisections = 24, coarse_bisections = 6;
  int alignments = 8;     ///< of the design shift
  bool markers = true;    ///< search the plane's optimum and fix
  int threads = 1;
  optim::SolverOptions solver; ///< of the markers' searches
};

/// The variables' indices into the design-variable table by case key or name ("cone.angle_deg"
/// or "cone_angle_deg"); throws std::invalid_argument naming the accepted ones.
std::size_t design_variable_index(const std::string& key_or_name);

/// The window of `c` in the plane of variables `x` and `y` (indices into the table, distinct).
DesignWindow design_window(const model::Case& c, std::size_t x, std::size_t y, const WindowOptions& options);

/// The margin of every condition the window draws, at one point of the plane (for tests and the
/// markers): names as DesignWindow's boundaries.
std::vector<std::pair<std::string, double>> window_margins(const model::Case& c, std::size_t x, std::size_t y, PlanePoint at,
                                                           int alignments);

} // namespace syncopt::design
