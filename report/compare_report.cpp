#include "syncopt/report/compare_report.hpp"

#include <iomanip>
#include <sstream>

#include "syncopt/report/results_json.hpp"

namespace syncopt::report {
namespace {

std::string shown(const nlohmann::json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

std::string percent(double margin) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(1) << margin * 100 << " %";
  return os.str();
}

nlohmann::json side_json(const constraints::GearAssessment& s) {
  return {{"feasible", s.feasible}, {"engagement_time_s", number_or_null(s.engagement_time_s)}};
}

} // namespace

nlohmann::json compare_json(const commands::CompareResult& r) {
  nlohmann::json gears = nlohmann::json::array();
  for (const commands::ComparedGear& g : r.gears) {
    nlohmann::json constraints = nlohmann::json::array();
    for (std::size_t k = 0; k < g.a.constraints.size() && k < g.b.constraints.size(); ++k) {
      const constraints::ConstraintResult &ra = g.a.constraints[k], &rb = g.b.constraints[k];
      constraints.push_back({{"name", ra.name}, {"margin_a", ra.margin}, {"margin_b", rb.margin}, {"difference", rb.margin - ra.margin},
                             {"satisfied_a", ra.satisfied()}, {"satisfied_b", rb.satisfied()}});
    }
    nlohmann::json changed = nlohmann::json::array();
    for (const commands::KeyChange& c : g.changed) changed.push_back({{"key", c.key}, {"a", c.a}, {"b", c.b}});
    gears.push_back({{"gear", g.gear}, {"a", side_json(g.a)}, {"b", side_json(g.b)}, {"constraints", constraints}, {"changed", changed}});
  }
  return {{"a", r.a_source}, {"b", r.b_source}, {"gears", gears}};
}

std::string compare_text(const commands::CompareResult& r) {
  std::ostringstream text;
  text << "check --compare: A = " << r.a_source << ", B = " << r.b_source << "\n";
  for (const commands::ComparedGear& g : r.gears) {
    const constraints::GearAssessment &a = g.a, &b = g.b;
    text << "\ngear " << g.gear << ": A " << (a.feasible ? "feasible" : "INFEASIBLE") << ", B " << (b.feasible ? "feasible" : "INFEASIBLE");
    if (a.engagement_time_s && b.engagement_time_s)
      text << std::fixed << std::setprecision(1) << "; engagement " << *a.engagement_time_s * 1e3 << " ms -> " << *b.engagement_time_s * 1e3
           << " ms (" << std::showpos << (*b.engagement_time_s - *a.engagement_time_s) * 1e3 << std::noshowpos << " ms)";
    text << "\n  " << std::left << std::setw(16) << "constraint" << std::right << std::setw(11) << "margin A" << std::setw(11) << "margin B"
         << std::setw(12) << "B - A" << "\n";
    for (std::size_t k = 0; k < a.constraints.size() && k < b.constraints.size(); ++k) {
      const constraints::ConstraintResult &ra = a.constraints[k], &rb = b.constraints[k];
      std::ostringstream diff;
      diff << std::fixed << std::setprecision(1) << std::showpos << (rb.margin - ra.margin) * 100 << " pp";
      text << "  " << std::left << std::setw(16) << ra.name << std::right << std::setw(11) << percent(ra.margin) << std::setw(11)
           << percent(rb.margin) << std::setw(12) << diff.str()
           << (ra.satisfied() != rb.satisfied() ? (rb.satisfied() ? "  restored" : "  broken") : "") << "\n";
    }
    text << "  what differs (" << g.changed.size() << (g.changed.size() == 1 ? " key" : " keys") << ")" << (g.changed.empty() ? "" : ":");
    for (const commands::KeyChange& c : g.changed) text << "\n    " << c.key << ": " << shown(c.a) << " -> " << shown(c.b);
    text << "\n";
  }
  return text.str();
}

} // namespace syncopt::report
