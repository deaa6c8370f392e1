#include "syncopt/commands/answer_sets.hpp"

#include <map>
#include <sstream>

#include "syncopt/commands/run_control.hpp"
#include "syncopt/common/text.hpp"
#include "syncopt/model/design_variables.hpp"

namespace syncopt::commands {
namespace {

bool is_array_of_objects_with(const nlohmann::json& j, const char* list, const char* key) {
  if (!j.is_object() || !j.contains(list) || !j[list].is_array() || j[list].empty()) return false;
  for (const nlohmann::json& e : j[list])
    if (!e.is_object() || !e.contains(key)) return false;
  return true;
}

std::vector<std::string> check_sets(const nlohmann::json& result, const std::string& which) {
  std::vector<std::string> out;
  bool any_failing = false;
  for (const nlohmann::json& g : result["gears"]) {
    if (g.value("feasible", true)) continue;
    any_failing = true;
    const nlohmann::json* chosen = nullptr;
    for (const nlohmann::json& f : g["fixes"]) {
      if (!f.value("feasible", false)) continue;
      const std::vector<std::string> free = f.value("free", std::vector<std::string>{});
      const bool match = which == "nearest" || (which == "all" && free.size() > 1) || (free.size() == 1 && free.front() == which);
      if (match) {
        chosen = &f;
        break;
      }
    }
    if (!chosen)
      throw OptionsError(which == "nearest" ? "from" : "pick", "gear " + std::to_string(g.value("gear", 0)) + " has no feasible fix" +
                                                                   (which == "nearest" ? "" : " '" + which + "'") + " in the check's result");
    std::istringstream words((*chosen)["set"].get<std::string>());
    for (std::string w; words >> w;)
      if (w != "--set") out.push_back(w);
  }
  if (!any_failing) throw OptionsError("from", "the check's every gear is feasible: there is no fix to apply");
  return out;
}

std::vector<std::string> optimise_sets(const nlohmann::json& result, const cases::CaseSet& set, const std::string& which) {
  std::map<int, const nlohmann::json*> best;
  for (const nlohmann::json& g : result["gears"]) {
    if (!g.value("recheck_feasible", false)) continue;
    const int gear = g.value("gear", 0);
    if (!best.count(gear) || g.value("objective_s", 0.0) < best[gear]->value("objective_s", 0.0)) best[gear] = &g;
  }
  if (best.empty()) throw OptionsError("from", "the optimisation found no re-checked feasible optimum to apply");
  std::vector<std::string> out;
  for (const auto& [gear, g] : best) {
    const bool rounded = which == "best" && g->contains("manufacturable") && (*g)["manufacturable"].value("feasible", false);
    const nlohmann::json& design = rounded ? (*g)["manufacturable"]["design"] : (*g)["design"];
    const cases::KeyAddress at = set.address_of(gear);
    const model::Case& c = set.gear(gear);
    if (design.contains("cone_count") && design["cone_count"].get<int>() != c.cone.count)
      out.push_back(at.prefix("cone.count") + "cone.count=" + std::to_string(design["cone_count"].get<int>()));
    for (const model::DesignVariableInfo& v : model::design_variables()) {
      const std::string name(v.name);
      if (!design.contains(name)) throw OptionsError("from", "the optimum of gear " + std::to_string(gear) + " has no " + name);
      out.push_back(at.prefix(v.case_key) + std::string(v.case_key) + "=" + common::shortest_number(design[name].get<double>()));
    }
  }
  return out;
}

std::vector<std::string> calibrate_sets(const nlohmann::json& result) {
  if (!result.value("estimates", false))
    throw OptionsError("from", "the fit is not an estimate (status " + result.value("status", std::string("?")) +
                                   "): calibrate's values are applied only where it converged inside every range");
  std::vector<std::string> out;
  for (const nlohmann::json& v : result["values"]) out.push_back(v["key"].get<std::string>() + "=" + common::shortest_number(v["value"].get<double>()));
  return out;
}

} // namespace

std::vector<std::string> answer_sets(const nlohmann::json& result, const cases::CaseSet& set, const AnswerPick& pick) {
  try {
    if (is_array_of_objects_with(result, "gears", "fixes")) {
      std::string which = pick.which.empty() ? "nearest" : pick.which;
      bool known = which == "nearest" || which == "all";
      for (const model::DesignVariableInfo& v : model::design_variables())
        if (which == v.name || which == v.case_key) {
          which = std::string(v.name); // the result lists a fix's variables by name
          known = true;
        }
      if (!known) throw OptionsError("pick", "'" + which + "': a check's fix is 'nearest', 'all' or one variable's case key (chamfer.angle_deg, ...)");
      return check_sets(result, which);
    }
    if (is_array_of_objects_with(result, "gears", "design") && is_array_of_objects_with(result, "gears", "solver")) {
      const std::string which = pick.which.empty() ? "best" : pick.which;
      if (which != "best" && which != "exact") throw OptionsError("pick", "'" + which + "': an optimum is 'best' (rounded where that passes) or 'exact'");
      return optimise_sets(result, set, which);
    }
    if (is_array_of_objects_with(result, "values", "key") && result.contains("estimates")) {
      if (!pick.which.empty() && pick.which != "fit") throw OptionsError("pick", "'" + pick.which + "': a fit is applied whole ('fit')");
      return calibrate_sets(result);
    }
  } catch (const nlohmann::json::exception& e) {
    throw OptionsError("from", std::string("not a result syncopt wrote: ") + e.what());
  }
  throw OptionsError("from", "not the JSON of check, optimise or calibrate (their --json, or check.json, optimise.json, calibration.json in --out)");
}

} // namespace syncopt::commands
