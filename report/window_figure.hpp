#pragma once
// The design window of a gear as a figure (design/window.hpp): the region where every condition
// holds shaded, each condition's zero-margin line (simulated ones dashed), the case's design, the
// plane's fastest design and the nearest feasible one marked.

#include <vector>

#include "syncopt/design/window.hpp"
#include "syncopt/report/gnuplot.hpp"

namespace syncopt::report {

/// `window_gearN.svg` and `.png`.
std::vector<Figure> window_figures(const design::DesignWindow& w);

/// One paragraph of what the figure shows: the plane, the feasible share, the markers.
std::string window_caption(const design::DesignWindow& w);

/// The condition lines in order, one colour each (colour-blind safe, Okabe and Ito).
std::string window_line_colour(std::size_t k);

} // namespace syncopt::report
