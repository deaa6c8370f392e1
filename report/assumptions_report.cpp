#include "syncopt/report/assumptions_report.hpp"

#include <iomanip>
#include <sstream>

#include "syncopt/report/results_json.hpp"

namespace syncopt::report {
namespace {

std::string number(double v) {
  std::ostringstream os;
  os << std::setprecision(4) << v;
  return os.str();
}

std::string percent(double margin) {
  std::ostringstream os;
  os << std::showpos << std::fixed << std::setprecision(1) << margin * 100 << " %";
  return os.str();
}

std::string verdict(bool feasible) { return feasible ? "feasible" : "infeasible"; }

// "0.096 .. 0.144", or factors on a list's elements.
std::string range_text(const design::ScreenedAssumption& a) {
  if (a.list) return "x" + number(a.low) + " .. x" + number(a.high);
  return number(a.low) + " .. " + number(a.high);
}

nlohmann::json end_json(const design::ScreenedEnd& e) {
  nlohmann::json j = {{"value", e.value}};
  if (!e.limited_by.empty()) j["limited_by"] = e.limited_by;
  if (!e.refused.empty()) {
    j["refused"] = e.refused;
    return j;
  }
  j["predicted_margin"] = e.predicted_margin;
  j["predicted_deciding"] = e.predicted_deciding;
  j["evaluated_margin"] = number_or_null(e.evaluated_margin);
  j["evaluated_deciding"] = e.evaluated_deciding;
  j["share"] = number_or_null(e.share);
  j["check_feasible"] = e.feasible ? nlohmann::json(*e.feasible) : nlohmann::json(nullptr);
  return j;
}

} // namespace

nlohmann::json screen_json(const design::AssumptionScreen& s) {
  nlohmann::json list = nlohmann::json::array();
  for (const design::ScreenedAssumption& a : s.ranked) {
    nlohmann::json gears = nlohmann::json::array();
    for (const design::ScreenedGear& g : a.gears)
      gears.push_back({{"gear", g.gear},
                       {"feasible", g.feasible},
                       {"margin", number_or_null(g.margin)},
                       {"deciding", g.deciding},
                       {"changes_verdict", g.flips()},
                       {"low", end_json(g.low)},
                       {"high", end_json(g.high)}});
    list.push_back({{"key", a.assumed.key},
                    {"unit", a.unit},
                    {"value", a.value},
                    {"list", a.list},
                    {"low", a.low},
                    {"high", a.high},
                    {"given_range", a.given_range},
                    {"line", a.assumed.line},
                    {"reason", a.assumed.reason},
                    {"changes_verdict", a.flips()},
                    {"share", number_or_null(a.share())},
                    {"gears", gears}});
  }
  return {{"assumptions", list}, {"skipped", s.skipped}, {"check_reruns", s.confirmations}};
}

namespace {

// The gears whose verdict an end changes (re-run by check), or the nearest predicted ones.
std::string gear_lines(const design::ScreenedAssumption& a, bool confirmed_only, double near_share) {
  std::ostringstream os;
  for (const design::ScreenedGear& g : a.gears)
    for (const design::ScreenedEnd* e : {&g.low, &g.high}) {
      if (!e->refused.empty()) continue;
      const bool changes = e->feasible && *e->feasible != g.feasible;
      if (confirmed_only ? !changes : e->share < near_share) continue;
      os << "      gear " << g.gear << " at " << number(e->value) << (a.list ? " (factor)" : "") << ": " << verdict(g.feasible)
         << " -> " << (e->feasible ? verdict(*e->feasible) + " by check" : "not re-run") << "; smallest margin " << g.deciding << " "
         << percent(g.margin) << " -> " << e->predicted_deciding << " " << percent(e->predicted_margin) << " predicted";
      if (e->evaluated_margin) os << ", " << e->evaluated_deciding << " " << percent(*e->evaluated_margin) << " evaluated";
      os << "\n";
    }
  return os.str();
}

} // namespace

std::string screen_text(const design::AssumptionScreen& s, const std::string& source, double relative_range) {
  std::ostringstream os;
  std::size_t changing = 0, near = 0;
  for (const auto& a : s.ranked) {
    if (a.flips()) ++changing;
    else if (a.share() >= s.confirm_share) ++near;
  }
  os << "assumptions, case " << source << ": " << s.ranked.size() << " assumed numbers, each over +-" << relative_range * 100
     << " % unless --range gives one; every margin linear from central differences over the design shift and evaluated at "
        "both ends of every range, check re-run at "
     << s.confirmations << " ends half way or more to the other verdict\n\n";
  auto row = [&](const design::ScreenedAssumption& a) {
    os << "  " << std::left << std::setw(44) << a.assumed.key << std::setw(12) << (a.list ? "list" : number(a.value)) << std::setw(22)
       << range_text(a) << std::setw(8) << a.unit << "line " << a.assumed.line << "\n";
    if (a.gears.empty()) return;
    for (const design::ScreenedEnd* e : {&a.gears[0].low, &a.gears[0].high})
      if (!e->limited_by.empty()) os << "      (range ends at " << number(e->value) << ": " << e->limited_by << ")\n";
  };
  os << "These can change the verdict within their range; measure them first (" << changing << "):\n";
  for (const auto& a : s.ranked)
    if (a.flips()) row(a), os << gear_lines(a, true, s.confirm_share);
  if (changing == 0) os << "  none\n";
  os << "\nClose to it: predicted at least half way to the other verdict, check unchanged (" << near << "):\n";
  for (const auto& a : s.ranked)
    if (!a.flips() && a.share() >= s.confirm_share) row(a), os << gear_lines(a, false, s.confirm_share);
  if (near == 0) os << "  none\n";
  os << "\nThe other " << s.ranked.size() - changing - near << " move no gear's smallest margin half way to zero";
  for (const auto& a : s.ranked)
    if (!a.flips() && a.share() < s.confirm_share) {
      os << "; the most: " << a.assumed.key << " (" << std::fixed << std::setprecision(0) << a.share() * 100 << " % of the way)";
      break;
    }
  os << ".\n";
  if (!s.skipped.empty()) os << "Not screened: " << s.skipped.size() << " (whole numbers, texts, values no selected gear takes; --json lists them)\n";
  return os.str();
}

nlohmann::json assumptions_json(const commands::AssumptionsResult& r) {
  nlohmann::json json = {{"case", r.source}, {"relative_range", r.relative_range}};
  json.update(screen_json(r.screen));
  return json;
}

std::string assumptions_text(const commands::AssumptionsResult& r) { return screen_text(r.screen, r.source, r.relative_range); }

} // namespace syncopt::report
