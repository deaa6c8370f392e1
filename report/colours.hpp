#pragma once
// One colour per gear in every figure (drag maps, convergence) and one sequence for any set of
// curves (a sweep's values): dark enough to read on white and on paper, no yellow; past the
// tenth the sequence repeats. Two-way outcomes use the Okabe-Ito pair that colour-blind readers
// tell apart (blue and vermillion), with different markers as well.

#include <string>

namespace syncopt::report {

/// gnuplot's `lc rgb '#...'` for the curve `index` (0-based) of a set.
inline std::string series_colour(int index) {
  static const char* const kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                                         "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#393b79"};
  const int n = static_cast<int>(sizeof kColours / sizeof kColours[0]);
  return std::string("lc rgb '") + kColours[(index % n + n) % n] + "'";
}

/// gnuplot's `lc rgb '#...'` for a gear (1-based).
inline std::string gear_colour(int gear) { return series_colour(gear - 1); }

/// Engaged / passed and failed, for readers with any colour vision.
inline constexpr const char* kPassColour = "#0072b2";
inline constexpr const char* kFailColour = "#d55e00";

} // namespace syncopt::report
