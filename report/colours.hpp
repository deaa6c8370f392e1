#pragma once
// One colour per gear in every figure (drag maps, convergence), dark enough to read on white and
// on paper; gears past the tenth repeat the sequence.

#include <string>

namespace syncopt::report {

/// gnuplot's `lc rgb '#...'` for a gear (1-based).
inline std::string gear_colour(int gear) {
  static const char* const kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                                         "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#393b79"};
  const int n = static_cast<int>(sizeof kColours / sizeof kColours[0]);
  return std::string("lc rgb '") + kColours[((gear - 1) % n + n) % n] + "'";
}

} // namespace syncopt::report
