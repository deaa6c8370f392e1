#pragma once
// How one engagement is shown: a readable summary, the JSON object scripts read, the trace
// CSV and the gnuplot figures (the paper's Figures 4 and 5).

#include <string>

#include <nlohmann/json.hpp>

#include "report/gnuplot.hpp"
#include "model/engagement.hpp"

namespace syncopt::report {

nlohmann::json engagement_to_json(const model::EngagementResult& r);
std::string engagement_to_text(const model::EngagementResult& r);
std::string trace_to_csv(const model::EngagementResult& r);

/// The sleeve-displacement and pressure figures; empty if gnuplot is missing (figures are
/// optional output, the CSV is not).
std::vector<Figure> engagement_figures(const model::EngagementResult& r, const std::string& csv);

} // namespace syncopt::report
