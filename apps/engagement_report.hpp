#pragma once
// How one engagement is shown: a readable summary, the JSON object scripts read, the trace
// CSV and the gnuplot figures (the paper's Figures 4 and 5).

#include <string>

#include <nlohmann/json.hpp>

#include "model/engagement.hpp"

namespace syncopt::apps {

nlohmann::json engagement_to_json(const model::EngagementResult& r);
std::string engagement_to_text(const model::EngagementResult& r);
std::string trace_to_csv(const model::EngagementResult& r);

/// Files a gnuplot script needs for the sleeve-displacement and pressure figures; empty if
/// gnuplot is missing (figures are optional output, the CSV is not).
struct Figure {
  std::string name;    ///< "sleeve_displacement.svg"
  std::string content;
};
std::vector<Figure> engagement_figures(const model::EngagementResult& r, const std::string& csv);

/// Runs a gnuplot script and returns what it wrote to the named outputs (in a temporary dir).
std::vector<Figure> run_gnuplot(const std::string& script, const std::string& data_name, const std::string& data,
                                const std::vector<std::string>& outputs);

} // namespace syncopt::apps
