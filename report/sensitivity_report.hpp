#pragma once
// sensitivity's result as people read it: a table per gear ranked by |elasticity|, and a tornado
// figure per gear (the engagement time's first-order change with each key 10 % down and up).

#include <string>
#include <vector>

#include "syncopt/design/sensitivity.hpp"
#include "syncopt/report/gnuplot.hpp"

namespace syncopt::report {

std::string sensitivity_table(const design::GearSensitivity& g);

/// tornado_gearN.svg/.png per gear.
std::vector<Figure> tornado_figures(const std::vector<design::GearSensitivity>& all);

} // namespace syncopt::report
