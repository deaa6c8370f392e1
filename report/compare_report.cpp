#include "syncopt/report/compare_report.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>
#include <utility>
#include <vector>

#include "syncopt/report/results_json.hpp"

namespace syncopt::report {
namespace {

std::string shown(const nlohmann::json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

std::string percent(double margin) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(1) << margin * 100 << " %";
  return os.str();
}

// The two designs' constraints paired by name: A's in its order, then those only B is judged by
// (a lined B against an unlined A); the side not judged by one is null.
using Pair = std::pair<const constraints::ConstraintResult*, const constraints::ConstraintResult*>;
std::vector<Pair> paired(const constraints::GearAssessment& a, const constraints::GearAssessment& b) {
  auto in = [](const constraints::GearAssessment& s, const std::string& name) -> const constraints::ConstraintResult* {
    for (const constraints::ConstraintResult& r : s.constraints)
      if (r.name == name) return &r;
    return nullptr;
  };
  std::vector<Pair> out;
  for (const constraints::ConstraintResult& r : a.constraints) out.emplace_back(&r, in(b, r.name));
  for (const constraints::ConstraintResult& r : b.constraints)
    if (!in(a, r.name)) out.emplace_back(nullptr, &r);
  return out;
}

nlohmann::json margin_or_null(const constraints::ConstraintResult* r) { return r ? nlohmann::json(r->margin) : nlohmann::json(nullptr); }

nlohmann::json side_json(const constraints::GearAssessment& s) {
  return {{"feasible", s.feasible}, {"engagement_time_s", number_or_null(s.engagement_time_s)}};
}

} // namespace

nlohmann::json compare_json(const commands::CompareResult& r) {
  nlohmann::json gears = nlohmann::json::array();
  for (const commands::ComparedGear& g : r.gears) {
    nlohmann::json constraints = nlohmann::json::array();
    for (const auto& [ra, rb] : paired(g.a, g.b)) {
      auto satisfied = [](const constraints::ConstraintResult* r) { return r ? nlohmann::json(r->satisfied()) : nlohmann::json(nullptr); };
      constraints.push_back({{"name", (ra ? ra : rb)->name},
                             {"margin_a", margin_or_null(ra)},
                             {"margin_b", margin_or_null(rb)},
                             {"difference", ra && rb ? nlohmann::json(rb->margin - ra->margin) : nlohmann::json(nullptr)},
                             {"satisfied_a", satisfied(ra)},
                             {"satisfied_b", satisfied(rb)}});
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
    std::size_t width = 16; // the longest name and a space, at least 16
    for (const auto& [ra, rb] : paired(a, b)) width = std::max(width, (ra ? ra : rb)->name.size() + 1);
    text << "\n  " << std::left << std::setw(static_cast<int>(width)) << "constraint" << std::right << std::setw(11) << "margin A" << std::setw(11) << "margin B"
         << std::setw(12) << "B - A" << "\n";
    for (const auto& [ra, rb] : paired(a, b)) {
      std::ostringstream diff;
      if (ra && rb) diff << std::fixed << std::setprecision(1) << std::showpos << (rb->margin - ra->margin) * 100 << " pp";
      else diff << "-";
      const std::string& name = (ra ? ra : rb)->name;
      text << "  " << std::left << std::setw(static_cast<int>(width)) << name << std::right << std::setw(11)
           << (ra ? percent(ra->margin) : "-") << std::setw(11) << (rb ? percent(rb->margin) : "-") << std::setw(12) << diff.str()
           << (ra && rb && ra->satisfied() != rb->satisfied() ? (rb->satisfied() ? "  restored" : "  broken") : "")
           << (!ra || !rb ? "  (judged for one design only)" : "") << "\n";
    }
    text << "  what differs (" << g.changed.size() << (g.changed.size() == 1 ? " key" : " keys") << ")" << (g.changed.empty() ? "" : ":");
    for (const commands::KeyChange& c : g.changed) text << "\n    " << c.key << ": " << shown(c.a) << " -> " << shown(c.b);
    text << "\n";
  }
  return text.str();
}

} // namespace syncopt::report
