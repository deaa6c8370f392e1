#pragma once
// life's figures: the axial reserve each lined gear uses against km, with the usable reserve;
// the hot body's face over the burst, shift by shift, with the lining's limit.

#include <string>
#include <vector>

#include "syncopt/commands/life.hpp"
#include "syncopt/report/gnuplot.hpp"

namespace syncopt::report {

/// reserve_used.svg/.png (every lined gear) and, where a gear has a burst,
/// burst_temperature.svg/.png.
std::vector<Figure> life_figures(const commands::LifeResult& r);

/// burst.csv: gear, shift, bulk_before_c, bulk_after_c, peak_c, limit_c; a header alone without a burst.
std::string burst_csv(const commands::LifeResult& r);

} // namespace syncopt::report
