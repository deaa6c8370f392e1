#include <algorithm>
#include "syncopt/model/design_variables.hpp"
#include "syncopt/report/prices_report.hpp"

#include <iomanip>
#include <sstream>

#include "syncopt/report/results_json.hpp"

namespace syncopt::report {
namespace {

std::string kind_name(design::Price::Kind k) {
  switch (k) {
    case design::Price::Kind::Condition: return "condition";
    case design::Price::Kind::Bound: return "bound";
    case design::Price::Kind::Parameter: return "parameter";
  }
  return "";
}

} // namespace

nlohmann::json prices_json(const design::GearPrices& g) {
  nlohmann::json j = {{"gear", g.gear}, {"objective", design::name_of(g.objective)}, {"feasible", g.feasible}, {"case_objective_s", g.case_s}};
  if (g.feasible) {
    nlohmann::json x = nlohmann::json::object();
    for (std::size_t i = 0; i < g.variables.size(); ++i) x[g.variables[i]] = g.x[i];
    j["optimum"] = x;
    j["optimum_s"] = g.optimum_s;
    nlohmann::json prices = nlohmann::json::array();
    for (const design::Price& p : g.prices)
      prices.push_back({{"kind", kind_name(p.kind)},
                        {"what", p.what},
                        {"step", p.step},
                        {"unit", p.unit},
                        {"change_s", number_or_null(p.change_s)},
                        {"one_sided", p.one_sided},
                        {"multiplier_change_s", number_or_null(p.multiplier_change_s)},
                        {"note", p.note}});
    j["prices"] = prices;
  }
  if (g.least) {
    nlohmann::json x = nlohmann::json::object();
    for (std::size_t i = 0; i < g.variables.size() && i < g.least->x.size(); ++i) x[g.variables[i]] = g.least->x[i];
    nlohmann::json violated = nlohmann::json::object();
    for (const auto& [name, m] : g.least->violated) violated[name] = m;
    nlohmann::json reliefs = nlohmann::json::array();
    for (const design::MarginRelief& r : g.least->reliefs) {
      nlohmann::json changes = nlohmann::json::object();
      for (const auto& [name, d] : r.changes) changes[name] = d;
      reliefs.push_back({{"what", r.what}, {"step", r.step}, {"unit", r.unit}, {"margin_changes", changes}});
    }
    j["least_violation"] = {{"design", x}, {"violated_margins", violated}, {"sum_of_squares", g.least->total}, {"reliefs", reliefs}};
  }
  return j;
}

namespace {

std::string step_text(const design::Price& p) {
  std::ostringstream os;
  if (p.kind == design::Price::Kind::Condition) os << std::showpos << p.step * 100 << " % margin";
  else os << std::showpos << p.step << (p.unit.empty() ? "" : " " + p.unit);
  return os.str();
}

std::string ms(const std::optional<double>& s) {
  if (!s) return "-";
  std::ostringstream os;
  os << std::showpos << std::fixed << std::setprecision(2) << *s * 1e3 << " ms";
  return os.str();
}

} // namespace

namespace {
// A design variable in the text as the case file names it ("cone.angle_deg"), as check's fixes do.
std::string as_case_key(const std::string& name) {
  for (const model::DesignVariableInfo& v : model::design_variables())
    if (v.name == name) return std::string(v.case_key);
  return name;
}
} // namespace

std::string prices_text(const design::GearPrices& g) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(2) << "gear " << g.gear << ": ";
  if (!g.feasible) {
    os << "no feasible design in the bounds (Ipopt from the case's design); the least total violation is at";
    if (g.least) {
      for (std::size_t i = 0; i < g.variables.size() && i < g.least->x.size(); ++i) os << (i ? ", " : " ") << as_case_key(g.variables[i]) << " " << g.least->x[i];
      os << "\n  still violated there:";
      for (const auto& [name, m] : g.least->violated) os << " " << name << " " << std::setprecision(1) << m * 100 << " %;";
    }
    os << "\n  what one step beyond the bounds or the geometry restores of those margins there:\n";
    if (g.least)
      for (const design::MarginRelief& r : g.least->reliefs) {
        std::ostringstream step;
        step << std::showpos << r.step << (r.unit.empty() ? "" : " " + r.unit);
        os << "    " << std::left << std::setw(38) << r.what << std::setw(12) << step.str() << std::right;
        for (const auto& [name, d] : r.changes) os << " " << name << " " << std::showpos << std::setprecision(1) << d * 100 << " %" << std::noshowpos;
        os << "\n";
      }
    os << "  (check's drag relief says how much less drag the map's conditions need)\n";
    return os.str();
  }
  os << "optimum " << g.optimum_s * 1e3 << " ms (case design " << g.case_s * 1e3 << " ms, objective " << design::name_of(g.objective) << ") at";
  for (std::size_t i = 0; i < g.variables.size(); ++i) os << (i ? ", " : " ") << as_case_key(g.variables[i]) << " " << g.x[i];
  auto label = [](const design::Price& p) { return p.what + (p.kind == design::Price::Kind::Condition ? " (required margin)" : ""); };
  std::size_t width = 38; // the longest label and two spaces
  for (const design::Price& p : g.prices) width = std::max(width, label(p).size() + 2);
  const int label_width = static_cast<int>(width);
  os << "\n  " << std::left << std::setw(label_width) << "limit" << std::setw(16) << "step" << std::right << std::setw(16) << "optimum change"
     << std::setw(20) << "multiplier says" << "\n";
  for (const design::Price& p : g.prices) {
    os << "  " << std::left << std::setw(label_width) << label(p) << std::setw(16) << step_text(p) << std::right << std::setw(16) << ms(p.change_s)
       << std::setw(20) << (p.multiplier_change_s ? ms(p.multiplier_change_s) : "") << (p.one_sided ? "  (one side)" : "")
       << (p.note.empty() ? "" : "  " + p.note) << "\n";
  }
  return os.str();
}

nlohmann::json prices_json(const commands::PricesResult& r) {
  nlohmann::json list = nlohmann::json::array();
  for (const design::GearPrices& g : r.gears) list.push_back(prices_json(g));
  return {{"case", r.source}, {"objective", design::name_of(r.objective)}, {"gears", list}};
}

std::string prices_text(const commands::PricesResult& r) {
  std::ostringstream os;
  os << "prices, case " << r.source << " (Ipopt; each price re-solved at + and - its step from the optimum, central "
     << "difference per step; an active condition's multiplier beside)\n\n";
  for (const design::GearPrices& g : r.gears) os << prices_text(g) << "\n";
  return os.str();
}

} // namespace syncopt::report
