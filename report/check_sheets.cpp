#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "syncopt/cases/case_schema.hpp"
#include "syncopt/cases/case_writer.hpp"
#include "syncopt/common/text.hpp"
#include "syncopt/design/nearest_fix.hpp"
#include "syncopt/report/fixes.hpp"
#include "syncopt/report/sheets.hpp"

namespace syncopt::report {
namespace {

SheetCell optional_ms(const std::optional<double>& t_s) { return t_s ? number_value(*t_s * 1e3) : text_value(""); }

Sheet summary_sheet(const commands::CheckResult& r) {
  Sheet s{"summary",
          {{"gear", "gear"},
           {"verdict", "verdict"},
           {"engagement_time_ms", "engagement time [ms]"},
           {"mean_engagement_time_ms", "mean over the pitch [ms]"},
           {"fails", "fails"},
           {"scope", "what the verdict covers"}},
          {}};
  for (const commands::CheckedGear& g : r.gears) {
    const constraints::GearAssessment& a = g.assessment;
    std::string fails;
    for (const std::string& f : design::failing_checks(a)) fails += (fails.empty() ? "" : ", ") + f;
    s.rows.push_back({number_value(a.design.gear.number), text_value(a.feasible ? "feasible" : "INFEASIBLE", a.feasible ? Tone::Ok : Tone::Bad),
                      optional_ms(a.engagement_time_s), optional_ms(a.mean_engagement_time_s()), text_value(fails),
                      text_value(constraints::scope_text(a))});
  }
  return s;
}

Sheet margins_sheet(const commands::CheckResult& r) {
  Sheet s{"margins",
          {{"gear", "gear"},
           {"constraint", "constraint"},
           {"margin_pct", "margin [%]"},
           {"value", "value"},
           {"limit", "limit"},
           {"unit", "unit of value and limit"},
           {"worst_shift", "worst point"},
           {"worst_engine_speed_rpm", "worst point engine speed [rpm]"},
           {"worst_oil_temp_c", "worst point oil [degC]"},
           {"detail", "detail"}},
          {}};
  for (const commands::CheckedGear& g : r.gears)
    for (const constraints::ConstraintResult& c : g.assessment.constraints) {
      const bool worst = c.worst.has_value();
      s.rows.push_back({number_value(g.assessment.design.gear.number), text_value(c.name), number_value(c.margin * 100, margin_tone(c.margin)),
                        std::isfinite(c.value) ? number_value(c.value) : text_value(""), std::isfinite(c.limit) ? number_value(c.limit) : text_value(""),
                        text_value(c.unit), text_value(worst ? c.worst->what : ""), worst ? number_value(c.worst->engine_speed_rpm) : text_value(""),
                        worst ? number_value(c.worst->oil_temp_c) : text_value(""), text_value(c.detail)});
    }
  return s;
}

Sheet fixes_sheet(const commands::CheckResult& r) {
  Sheet s{"fixes",
          {{"gear", "gear"},
           {"fix", "fix"},
           {"free", "free"},
           {"key", "key"},
           {"from", "from"},
           {"to", "to"},
           {"unit", "unit"},
           {"scaled_distance", "distance (scaled)"},
           {"engagement_time_ms", "engagement time [ms]"},
           {"nearest_limit", "nearest limit"},
           {"apply", "write it into the case"}},
          {}};
  for (const commands::CheckedGear& g : r.gears) {
    int k = 0;
    for (const design::DesignFix& f : g.fixes) {
      if (!f.feasible) continue;
      ++k;
      for (const design::FixChange& c : f.changes)
        s.rows.push_back({number_value(g.assessment.design.gear.number), number_value(k), text_value(fix_freedom(f)), text_value(c.key),
                          number_value(c.from), number_value(c.to), text_value(c.unit), number_value(f.distance),
                          optional_ms(f.recheck.engagement_time_s), text_value(fix_margin_text(f)),
                          text_value(case_apply_line(r.source, set_line(f, g.address)))});
    }
  }
  return s;
}

Sheet inputs_sheet(const commands::CheckResult& r) {
  Sheet s{"inputs", {{"gear", "gear"}, {"key", "key"}, {"value", "value"}, {"unit", "unit"}}, {}};
  for (const commands::CheckedGear& g : r.gears) {
    const nlohmann::json all = cases::case_to_json(g.scoped);
    for (const auto& [section, keys] : all.items()) {
      if (!keys.is_object()) continue;
      for (const auto& [key, value] : keys.items()) {
        const std::string path = section + "." + key;
        const cases::KeySpec* spec = cases::find_key(path);
        SheetCell cell = value.is_number() ? number_value(value.get<double>()) : value.is_string() ? text_value(value.get<std::string>()) : text_value(value.dump());
        s.rows.push_back({number_value(g.scoped.gear.number), text_value(path), cell, text_value(spec ? std::string(spec->unit) : "")});
      }
    }
  }
  return s;
}

void flatten(const std::string& prefix, const nlohmann::json& j, Sheet& s) {
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) flatten(prefix.empty() ? key : prefix + "." + key, value, s);
    return;
  }
  s.rows.push_back({text_value(prefix), j.is_number() ? number_value(j.get<double>()) : text_value(j.is_string() ? j.get<std::string>() : j.dump())});
}

Sheet provenance_sheet(const nlohmann::json& provenance) {
  Sheet p{"provenance", {{"item", "item"}, {"value", "value"}}, {}};
  flatten("", provenance, p);
  return p;
}

} // namespace

std::vector<Sheet> sweep_sheets(const commands::SweepResult& r, const nlohmann::json& provenance) {
  Sheet s{"sweep", {{"value", r.param}, {"outcome", "outcome"}, {"cause", "cause"}, {"total_time_ms", "total time [ms]"}, {"sync_time_ms", "synchronisation time [ms]"}}, {}};
  for (int p = 0; p < model::kPhaseCount; ++p) {
    const std::string phase(model::name_of(static_cast<model::Phase>(p)));
    s.columns.push_back({phase + "_end_ms", phase + " ends [ms]"});
  }
  for (const commands::SweepPoint& pt : r.points) {
    char* end = nullptr;
    const double number = std::strtod(pt.value.c_str(), &end);
    const bool numeric = end && *end == '\0' && !pt.value.empty() && std::isfinite(number);
    const bool engaged = pt.result.outcome == model::Outcome::Engaged;
    std::vector<SheetCell> row = {numeric ? number_value(number) : text_value(pt.value),
                                  text_value(model::name_of(pt.result.outcome), engaged ? Tone::Ok : Tone::Bad), text_value(pt.result.cause),
                                  optional_ms(pt.result.total_time_s), optional_ms(pt.result.sync_time_s)};
    for (int p = 0; p < model::kPhaseCount; ++p)
      row.push_back(p < static_cast<int>(pt.result.phases.size()) ? number_value(pt.result.phases[static_cast<std::size_t>(p)].end_s * 1e3) : text_value(""));
    s.rows.push_back(std::move(row));
  }
  return {s, provenance_sheet(provenance)};
}

std::vector<Sheet> check_sheets(const commands::CheckResult& r, const nlohmann::json& provenance) {
  return {summary_sheet(r), margins_sheet(r), fixes_sheet(r), inputs_sheet(r), provenance_sheet(provenance)};
}

std::vector<std::pair<std::string, std::string>> check_csv_files(const commands::CheckResult& r, const nlohmann::json& provenance) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const Sheet& s : check_sheets(r, provenance)) out.emplace_back("check_" + s.name + ".csv", sheet_csv(s));
  return out;
}

std::string sheet_csv(const Sheet& s) {
  std::string out;
  for (std::size_t i = 0; i < s.columns.size(); ++i) out += (i ? "," : "") + s.columns[i].csv;
  out += "\n";
  for (const auto& row : s.rows) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i) out += ",";
      if (row[i].is_number) {
        char text[40];
        std::snprintf(text, sizeof text, "%.17g", row[i].number);
        out += text;
      } else {
        out += common::csv_field(row[i].text);
      }
    }
    out += "\n";
  }
  return out;
}

} // namespace syncopt::report
