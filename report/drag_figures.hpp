#pragma once
// Pi_D against engine speed for every gear: one figure per shift direction and oil temperature
// (the paper's Figures 8 and 9). Used by `dragmap` and `maps`.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "syncopt/report/engagement_report.hpp"
#include "syncopt/model/drag_map.hpp"

namespace syncopt::report {

/// A point's breakdown with one sign convention for every shift: positive opposes
/// synchronisation, and the components sum to the point's peak_opposing_nm (t_d_nm).
model::DragBreakdown opposing_breakdown(const model::DragMapPoint& p);

/// One point as `dragmap --json` lists it (breakdown with opposing_breakdown's sign).
nlohmann::json dragmap_point_json(const model::DragMapPoint& p);

/// The drag-map CSV (`dragmap.csv`'s columns) of these points.
std::string dragmap_csv(const std::vector<model::DragMapPoint>& points);

/// pi_d_{down,up}_<T>C.{svg,png} for each temperature (m20C is -20 degC): each gear's Pi_D curve
/// and, in the gear's colour, its binding capacity on the same scale (the lower of T_C,max and
/// T_B,max with their margins, from `gears`), so that a curve above its line is infeasible.
std::vector<Figure> dragmap_figures(const std::string& csv, const std::vector<double>& temps_c,
                                    const std::vector<model::DragMapPoint>& points, const std::vector<model::Case>& gears);

} // namespace syncopt::report
