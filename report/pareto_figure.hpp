#pragma once
// pareto's files: the front as CSV (pareto.csv) and its figure with the knee and the case's design.

#include <string>
#include <vector>

#include "syncopt/design/pareto.hpp"
#include "syncopt/report/gnuplot.hpp"

namespace syncopt::report {

/// index, knee, every design variable, objective_s, the measure and its epsilon bound, solver, status, feasible.
std::string front_csv(const design::Front& f);

/// pareto.svg/.png: the front, its knee and the case's design (`baseline_s`, `baseline_measure`),
/// each point numbered as its front_N.toml.
std::vector<Figure> front_figures(const design::Front& f, double baseline_s, double baseline_measure);

} // namespace syncopt::report
