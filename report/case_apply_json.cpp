#include "syncopt/report/case_apply_json.hpp"

namespace syncopt::report {

nlohmann::json case_apply_json(const commands::CaseApplyResult& r) {
  nlohmann::json changes = nlohmann::json::array();
  for (const commands::AppliedChange& c : r.changes)
    changes.push_back({{"set", c.set}, {"table", c.table}, {"key", c.key}, {"value", c.value}, {"was", c.was},
                       {"origin", c.origin.empty() ? nlohmann::json(nullptr) : nlohmann::json(c.origin)}});
  return {{"source", r.source}, {"written", r.written ? nlohmann::json(*r.written) : nlohmann::json(nullptr)}, {"changes", changes}, {"diff", r.diff}};
}

} // namespace syncopt::report
