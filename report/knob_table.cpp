#include "syncopt/report/knob_table.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "syncopt/common/text.hpp"
#include "syncopt/report/fixes.hpp"

namespace syncopt::report {

std::string knob_changes_text(const design::KnobEffect& e) {
  std::string out;
  for (const design::KnobChange& k : e.changes)
    out += (out.empty() ? "" : "; ") + k.key + " " + common::readable_number(k.from) + " to " + common::readable_number(k.to) +
           (k.unit.empty() ? "" : " " + k.unit);
  return out;
}

std::string knob_verdict_text(const design::KnobEffect& e) {
  if (e.passes) return "passes";
  std::string out = "still fails";
  for (std::size_t i = 0; i < e.still_failing.size(); ++i) out += (i ? ", " : ": ") + e.still_failing[i];
  return out;
}

std::string knob_set_words(const design::KnobEffect& e) {
  std::string out;
  for (const design::KnobChange& k : e.changes) out += (out.empty() ? "" : " ") + std::string("--set ") + k.key + "=" + common::shortest_number(k.to);
  return out;
}

std::string knob_table_text(const design::KnobTable& t, const std::string& source) {
  if (t.rows.empty()) return "";
  std::ostringstream os;
  os << std::fixed << std::setprecision(1);
  os << "  what the drag model's own knobs give at " << t.at.at.what << ", " << std::setprecision(0) << t.at.at.engine_speed_rpm << " rpm, "
     << t.at.at.oil_temp_c << " degC (" << t.at.constraint << " needs " << std::setprecision(1) << t.at.reduction_nm()
     << " N m less drag); each alone, then together:\n";
  std::size_t width = 0;
  for (const design::KnobEffect& e : t.rows) width = std::max(width, e.what.size());
  for (const design::KnobEffect& e : t.rows) {
    // A step can raise the drag at the point (less bearing drag moves the free shaft's idle speed).
    const bool adds = e.removed_nm() < -0.05;
    os << "    " << std::left << std::setw(static_cast<int>(width)) << e.what << std::right << (adds ? "  adds    " : "  removes ") << std::setw(6)
       << std::abs(e.removed_nm()) << " N m, " << knob_verdict_text(e) << "\n";
    if (e.changes.size() <= 3) os << "      (" << knob_changes_text(e) << ")\n";
    if (e.passes) os << "      " << case_apply_line(source, knob_set_words(e)) << "\n";
  }
  const bool any = std::any_of(t.rows.begin(), t.rows.end(), [](const design::KnobEffect& e) { return e.passes; });
  if (!any) os << "    none of these steps restores the gear\n";
  return os.str();
}

nlohmann::json knob_table_json(const design::KnobTable& t) {
  nlohmann::json rows = nlohmann::json::array();
  for (const design::KnobEffect& e : t.rows) {
    nlohmann::json changes = nlohmann::json::array();
    for (const design::KnobChange& k : e.changes) changes.push_back({{"key", k.key}, {"unit", k.unit}, {"from", k.from}, {"to", k.to}});
    rows.push_back({{"what", e.what}, {"changes", changes}, {"drag_before_nm", e.drag_before_nm}, {"drag_after_nm", e.drag_after_nm},
                    {"removed_nm", e.removed_nm()}, {"passes", e.passes}, {"still_failing", e.still_failing},
                    {"set", knob_set_words(e)}});
  }
  if (t.rows.empty()) return nullptr;
  return {{"constraint", t.at.constraint},
          {"at", {{"what", t.at.at.what}, {"engine_speed_rpm", t.at.at.engine_speed_rpm}, {"oil_temp_c", t.at.at.oil_temp_c}}},
          {"reduction_needed_nm", t.at.reduction_nm()},
          {"rows", rows}};
}

} // namespace syncopt::report
