#pragma once
// How one engagement is shown: a readable summary, the JSON object scripts read, the trace
// CSV and the gnuplot figures.

#include <string>

#include <nlohmann/json.hpp>

#include "syncopt/report/gnuplot.hpp"
#include "syncopt/model/engagement.hpp"

namespace syncopt::report {

nlohmann::json engagement_to_json(const model::EngagementResult& r);
std::string engagement_to_text(const model::EngagementResult& r);
/// +1 or -1: the factor that makes a torque on the gear positive toward synchronism (set by the
/// initial slip), the one sign of every output's torques (docs/model.md 1).
double toward_synchronism(const model::EngagementResult& r);

std::string trace_to_csv(const model::EngagementResult& r);

/// The engagement as a scope shows it, `engagement.{svg,png}`: stacked panels on one time axis
/// (sleeve position; gear and sleeve speeds; P1, P2 and P_IN; sleeve force; cone, chamfer and
/// drag torques), the phases as shaded bands with their names, a title block and a failure
/// marked with its cause; and the paper's Figures 4 and 5 (`sleeve_displacement`,
/// `chamber_pressures`). Empty if gnuplot is missing (figures are optional output, the CSV is not).
std::vector<Figure> engagement_figures(const model::Case& c, const model::EngagementResult& r, const std::string& csv);

/// The title block's lines: the shift and its conditions; the outcome.
std::string engagement_title(const model::Case& c, const model::EngagementResult& r);
std::string engagement_outcome_line(const model::EngagementResult& r);

} // namespace syncopt::report
