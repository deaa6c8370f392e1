#pragma once
// sweep's figure: the sleeve's displacement against time, one series per swept value.

#include <cstddef>
#include <string>
#include <vector>

#include "syncopt/commands/sweep.hpp"
#include "syncopt/report/gnuplot.hpp"

namespace syncopt::report {

/// What a figure can show: a series of at most kSweepFigureSamples points (the sweep thins its
/// traces to this: commands::SweepOptions::trace_samples), and at most kSweepFigureSeries series
/// (evenly chosen, both ends kept); sweep.csv keeps every value.
inline constexpr std::size_t kSweepFigureSamples = 400, kSweepFigureSeries = 12;

/// sleeve_displacement.svg/.png; the legend in the schema's words ("cone half angle alpha = 7 deg"),
/// a failed value dashed.
std::vector<Figure> sweep_figures(const std::string& param, const std::vector<commands::SweepPoint>& points);

} // namespace syncopt::report
