#include "syncopt/report/fixes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <sstream>

#include "syncopt/common/text.hpp"
#include "syncopt/constraints/names.hpp"
#include "syncopt/model/design_variables.hpp"
#include "syncopt/optim/backend.hpp"
#include "syncopt/report/knob_table.hpp"
#include "syncopt/report/results_json.hpp"

namespace syncopt::report {

// A fix as the user applies it: --set lines (gear-prefixed in a file of several gears, under the
// synchroniser for a key both its sides share) and a TOML patch.
std::string set_line(const design::DesignFix& f, const cases::KeyAddress& at) {
  std::string out;
  for (const auto& c : f.changes)
    out += (out.empty() ? "" : " ") + std::string("--set ") + at.prefix(c.key) + c.key + "=" + common::shortest_number(c.to);
  return out;
}

std::string shared_note(const design::DesignFix& f, const cases::KeyAddress& at) {
  for (const auto& c : f.changes)
    if (at.shared(c.key))
      return "synchroniser " + at.synchroniser + "'s " + c.key + " is gear " + std::to_string(at.other_side) + "'s too: check gear " +
             std::to_string(at.other_side) + " again";
  return "";
}

std::string toml_patch(const design::DesignFix& f, const cases::KeyAddress& at) {
  std::string out, table;
  for (const auto& c : f.changes) {
    if (at.table(c.key) != table) {
      table = at.table(c.key);
      out += table + "\n";
    }
    out += c.key + " = " + common::shortest_number(c.to) + "   # was " + common::readable_number(c.from) + " " + c.unit + "\n";
  }
  return out;
}

nlohmann::json fixes_json(const std::vector<design::DesignFix>& fixes, const cases::KeyAddress& at) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& f : fixes) {
    nlohmann::json changes = nlohmann::json::array();
    for (const auto& c : f.changes) changes.push_back({{"key", c.key}, {"unit", c.unit}, {"from", c.from}, {"to", c.to}});
    nlohmann::json margins = nlohmann::json::object();
    for (const auto& r : f.recheck.constraints) margins[r.name] = r.margin;
    list.push_back({{"free", f.free}, {"changes", changes}, {"scaled_distance", f.distance}, {"feasible", f.feasible},
                    {"engagement_time_s", number_or_null(f.recheck.engagement_time_s)}, {"margins", margins},
                    {"set", set_line(f, at)}, {"toml", toml_patch(f, at)}, {"shared_note", shared_note(f, at)},
                    {"solver_status", optim::name_of(f.status)}, {"evaluations", f.evaluations}});
    if (f.asked.any()) {
      nlohmann::json tolerances = nlohmann::json::array(), ends = nlohmann::json::array();
      for (const design::DrawingTolerance& t : f.asked.tolerances) {
        const model::DesignVariableInfo& v = model::design_variables().at(t.variable);
        tolerances.push_back({{"key", v.case_key}, {"plus_minus", t.plus_minus}, {"unit", v.unit}});
      }
      for (std::size_t k = 0; k < f.ends.size(); ++k) {
        nlohmann::json end_margins = nlohmann::json::object();
        for (const auto& r : f.ends[k].recheck.constraints) end_margins[r.name] = r.margin;
        ends.push_back({{"corner", f.asked.corner_name(k)}, {"feasible", f.ends[k].recheck.feasible}, {"margins", end_margins},
                        {"engagement_time_s", number_or_null(f.ends[k].recheck.engagement_time_s)}});
      }
      list.back()["asked"] = {{"margin_pct", f.asked.margin * 100}, {"tolerances", tolerances}};
      list.back()["tolerance_ends"] = ends;
      if (f.smallest)
        list.back()["smallest_condition"] = {{"name", f.smallest->name}, {"condition", f.smallest->condition}, {"margin", f.smallest->margin},
                                             {"at", f.smallest_at}};
    }
  }
  return list;
}

namespace {
// The case key a design variable is written as ("chamfer_angle_deg" -> "chamfer.angle_deg").
std::string case_key_of(const std::string& name) {
  for (const model::DesignVariableInfo& v : model::design_variables())
    if (v.name == name) return std::string(v.case_key);
  return name;
}

// The margin the case requires of a constraint on top of its limit (0: none of its own).
double required_margin(std::string_view name, const model::DesignRequirements& q) {
  if (name == constraints::names::kConeLock || name == constraints::names::kConeLockEndOfLife) return q.lock_margin;
  if (name == constraints::names::kBlocking || name == constraints::names::kBlockingEndOfLife) return q.blocking_margin;
  if (name == constraints::names::kSyncCapacity) return q.sync_margin;
  if (name == constraints::names::kBlockOut) return q.block_out_margin;
  if (name == constraints::names::kIndexing) return q.indexing_margin;
  return 0;
}
} // namespace

std::string fix_freedom(const design::DesignFix& f) { return f.free.size() == 1 ? case_key_of(f.free.front()) + " alone" : "all variables"; }

std::string asked_text(const design::FixRequirements& asked) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(1);
  if (asked.margin > 0) os << asked.margin * 100 << " % above every required margin";
  if (!asked.tolerances.empty()) {
    os << (asked.margin > 0 ? ", " : "") << "at both ends of ";
    for (std::size_t t = 0; t < asked.tolerances.size(); ++t) {
      const model::DesignVariableInfo& v = model::design_variables().at(asked.tolerances[t].variable);
      os << (t ? " and " : "") << v.case_key << " +-" << common::shortest_number(asked.tolerances[t].plus_minus) << " " << v.unit;
    }
  }
  return os.str();
}

std::string fix_margin_text(const design::DesignFix& f) {
  if (f.asked.any() && f.smallest) { // the smallest over the design and its tolerances' ends, against what was asked
    const constraints::ConstraintResult& r = *f.smallest;
    const std::string name = r.name + (r.condition.empty() ? "" : " " + r.condition);
    const std::string at = f.smallest_at == "the design" ? "" : " at " + f.smallest_at;
    std::ostringstream os;
    os << std::fixed << std::setprecision(1);
    if (r.margin >= 0 && r.margin < 5e-4) { // as without a buffer: on its limit, not "0.0 %"
      const double required = required_margin(r.name, f.recheck.design.requirements);
      os << name << (required > 0 ? " meets its required " : " exactly at its limit");
      if (required > 0) os << required * 100 << " % exactly";
      os << at;
    } else {
      os << "smallest margin " << r.margin * 100 << " %, " << name << at;
    }
    os << "; asked " << asked_text(f.asked);
    return os.str();
  }
  const constraints::ConstraintResult* smallest = nullptr;
  for (const auto& r : f.recheck.constraints)
    if (!smallest || r.margin < smallest->margin) smallest = &r;
  if (!smallest) return "";
  std::ostringstream os;
  os << std::fixed << std::setprecision(1);
  // A fix sits on the nearest limit: below 0.05 % "0.0 %" would read as no margin at all.
  if (smallest->margin >= 0 && smallest->margin < 5e-4) {
    const double required = required_margin(smallest->name, f.recheck.design.requirements);
    os << smallest->name;
    if (required > 0) os << " meets its required " << required * 100 << " % exactly";
    else os << " exactly at its limit";
  } else {
    os << "smallest margin " << smallest->margin * 100 << " %";
  }
  return os.str();
}

std::string fix_changes_text(const design::DesignFix& f) {
  std::string out;
  for (const auto& c : f.changes)
    out += (out.empty() ? "" : "; ") + c.key + " " + common::readable_number(c.from) + " to " + common::shortest_number(c.to) + " " + c.unit;
  return out;
}

std::string fix_sentence(const design::DesignFix& f, const cases::KeyAddress& at) {
  std::ostringstream os;
  os << fix_freedom(f) << " (distance " << std::fixed << std::setprecision(3) << f.distance;
  if (f.recheck.engagement_time_s) os << ", engages in " << std::setprecision(1) << *f.recheck.engagement_time_s * 1e3 << " ms";
  const std::string margin = fix_margin_text(f);
  if (!margin.empty()) os << ", " << margin;
  os << "): " << set_line(f, at);
  return os.str();
}

std::string design_set_words(const model::Case& from, const model::Case& to, const cases::KeyAddress& at) {
  std::string out;
  auto add = [&](std::string_view key, double value) { out += (out.empty() ? "" : " ") + std::string("--set ") + at.prefix(key) + std::string(key) + "=" + common::shortest_number(value); };
  if (to.cone.count != from.cone.count) add("cone.count", to.cone.count);
  for (const model::DesignVariableInfo& v : model::design_variables()) {
    model::Case a = from, b = to;
    if (v.si(b) == v.si(a)) continue;
    // 12 significant digits: the conversion from SI leaves noise in the last bits (125.09999999999998 for 125.1).
    char text[32];
    std::snprintf(text, sizeof text, "%.12g", v.si(b) / v.si_per_unit);
    add(v.case_key, std::strtod(text, nullptr));
  }
  return out;
}

std::string case_apply_line(const std::string& source, const std::string& set_words) {
  const bool plain = !source.empty() && source.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_./-") == std::string::npos;
  std::string quoted = "'";
  for (char ch : source) quoted += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return "syncopt case apply " + (plain ? source : quoted + "'") + " " + set_words + " --in-place";
}

std::string fixes_text(const std::vector<design::DesignFix>& fixes, const constraints::GearAssessment& a, const cases::KeyAddress& at,
                       const std::string& source) {
  const int gear = a.design.gear.number;
  std::ostringstream os;
  os << "\ngear " << gear << ": the nearest feasible designs (smallest change in the design variables scaled by their bounds):\n";
  const design::DesignFix* nearest = nullptr;
  bool any = false;
  for (const auto& f : fixes) {
    if (!f.feasible) continue;
    if (!nearest) nearest = &f;
    any = true;
    const std::string sentence = fix_sentence(f, at);
    const std::size_t colon = sentence.find("): ");
    os << "  " << sentence.substr(0, colon + 1) << ":\n    " << sentence.substr(colon + 3) << "\n";
    if (const std::string note = shared_note(f, at); !note.empty()) os << "    (" << note << ")\n";
  }
  if (!any)
    os << "  " << no_fix_text(a) << "; `syncopt prices --gear " << gear
       << "` gives the design of least total violation and what stays violated there\n";
  for (const std::string& line : relief_lines(design::drag_relief(a))) os << "  " << line << "\n";
  if (nearest) os << "  to write the nearest into the case (or any of them, by its --set words):\n    " << case_apply_line(source, set_line(*nearest, at)) << "\n";
  return os.str();
}

std::vector<std::string> relief_lines(const std::vector<design::DragRelief>& relief) {
  // Constraints that need the same reduction at the same point (block_out and indexing share
  // their limit) are said once.
  std::vector<std::pair<std::string, std::string>> lines; // names, what they need
  for (const design::DragRelief& r : relief) {
    std::ostringstream need;
    need << std::fixed << std::setprecision(1) << r.reduction_nm() << " N m less drag at " << r.at.what << ", " << std::setprecision(0)
         << r.at.engine_speed_rpm << " rpm, " << r.at.oil_temp_c << " degC (drag " << std::setprecision(1) << r.drag_nm << " N m, limit "
         << r.limit_nm << " N m)";
    auto same = std::find_if(lines.begin(), lines.end(), [&](const auto& l) { return l.second == need.str(); });
    if (same != lines.end()) same->first += " and " + r.constraint;
    else lines.push_back({r.constraint, need.str()});
  }
  std::vector<std::string> out;
  for (const auto& [names, need] : lines) out.push_back(names + (names.find(" and ") == std::string::npos ? " needs " : " need ") + need);
  return out;
}

nlohmann::json relief_json(const std::vector<design::DragRelief>& relief) {
  nlohmann::json list = nlohmann::json::array();
  for (const design::DragRelief& r : relief)
    list.push_back({{"constraint", r.constraint}, {"reduction_nm", r.reduction_nm()}, {"drag_nm", r.drag_nm}, {"limit_nm", r.limit_nm},
                    {"previous_gear", r.at.previous_gear}, {"upshift", r.at.upshift}, {"engine_speed_rpm", r.at.engine_speed_rpm},
                    {"oil_temp_c", r.at.oil_temp_c}});
  return list;
}

std::string no_fix_text(const constraints::GearAssessment& a) {
  const std::vector<std::string> proven = design::violated_over_bounds(a.design, a.map);
  if (proven.empty())
    return "the search found none in the bounds (all variables together, from the case's design and, where a "
           "time-minimising search from several starts found a feasible design, from that design)";
  return "no design within the bounds restores it: " + common::join(proven, ", ") + (proven.size() == 1 ? " is" : " are") +
         " violated over the whole box of the bounds (closed form at its most favourable corner)";
}

nlohmann::json checked_gear_json(const constraints::GearAssessment& a, const std::vector<design::DesignFix>& fixes, const cases::KeyAddress& at,
                                 const design::KnobTable& knobs) {
  nlohmann::json g = assessment_to_json(a);
  if (!a.feasible) {
    g["violated_over_bounds"] = design::violated_over_bounds(a.design, a.map);
    g["fixes"] = fixes_json(fixes, at);
    g["drag_relief"] = relief_json(design::drag_relief(a));
    g["drag_knobs"] = knob_table_json(knobs);
  }
  return g;
}

nlohmann::json whatif_gear_json(const model::Case& c, const std::vector<double>& temps_c, const std::vector<design::TemperatureCheck>& checks,
                                const cases::KeyAddress& at) {
  nlohmann::json by_t = nlohmann::json::array();
  nlohmann::json all_fixes = nlohmann::json::array();
  std::vector<std::string> nominal_failed;
  for (std::size_t t = 0; t < temps_c.size(); ++t) {
    const constraints::GearAssessment& a = checks[t].assessment;
    const auto& design = a.shifts.front().result;
    const std::vector<std::string> fails = design::failing_checks(a);
    if (t == 0) nominal_failed = fails; // the nominal temperature comes first
    std::vector<std::string> flipped;
    for (const auto& f : fails)
      if (std::find(nominal_failed.begin(), nominal_failed.end(), f) == nominal_failed.end()) flipped.push_back(f);
    nlohmann::json entry = {{"oil_temp_c", temps_c[t]},
                            {"feasible", a.feasible},
                            {"outcome", model::name_of(design.outcome)},
                            {"engagement_time_s", number_or_null(design.total_time_s)},
                            {"sync_time_s", number_or_null(design.sync_time_s)},
                            {"failing", fails},
                            {"flipped", flipped}};
    if (!a.feasible) {
      entry["fixes"] = fixes_json(checks[t].fixes, at);
      entry["drag_relief"] = relief_json(design::drag_relief(a));
      for (const design::DesignFix& f : checks[t].fixes)
        if (f.feasible)
          all_fixes.push_back({{"oil_temp_c", temps_c[t]}, {"set", set_line(f, at)},
                               {"engagement_time_s", number_or_null(f.recheck.engagement_time_s)}, {"scaled_distance", f.distance}});
    }
    by_t.push_back(entry);
  }
  return {{"gear", c.gear.number}, {"by_temperature", by_t}, {"fixes", all_fixes}};
}

} // namespace syncopt::report
