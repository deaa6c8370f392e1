#include "syncopt/commands/compare.hpp"

#include <algorithm>
#include <map>
#include <mutex>

#include "syncopt/cases/case_writer.hpp"
#include "syncopt/commands/feasibility.hpp"
#include "syncopt/commands/gears.hpp"
#include "syncopt/model/design_variables.hpp"
#include "syncopt/commands/option_rules.hpp"
#include "syncopt/model/oil.hpp"
#include "syncopt/parallel/work_pool.hpp"

namespace syncopt::commands {
namespace {

// "section.key" -> value in file units, from the writer's JSON (so it covers every key).
std::map<std::string, nlohmann::json> flat_keys(const model::Case& c) {
  std::map<std::string, nlohmann::json> out;
  const nlohmann::json all = cases::case_to_json(c); // named: items() of a temporary would dangle
  for (const auto& [section, keys] : all.items())
    if (keys.is_object())
      for (const auto& [key, value] : keys.items()) out[section + "." + key] = value;
  return out;
}

std::vector<KeyChange> changed_keys(const model::Case& a, const model::Case& b) {
  std::vector<KeyChange> out;
  const auto ka = flat_keys(a), kb = flat_keys(b);
  for (const auto& [key, va] : ka) {
    const auto it = kb.find(key);
    if (it != kb.end() && it->second == va) continue;
    out.push_back({key, va, it == kb.end() ? nlohmann::json(nullptr) : it->second});
  }
  for (const auto& [key, vb] : kb)
    if (!ka.count(key)) out.push_back({key, nullptr, vb});
  return out;
}

// B's gear of A's number; a gear B lacks is said of B, whether the options named it or not.
const model::Case& counterpart(const cases::CaseSet& b, const model::Case& a, bool one_gear_chosen) {
  const auto in_b = std::find_if(b.gears.begin(), b.gears.end(), [&](const model::Case& g) { return g.gear.number == a.gear.number; });
  if (in_b != b.gears.end()) return *in_b;
  std::string known;
  for (const model::Case& g : b.gears) known += (known.empty() ? "" : ", ") + std::to_string(g.gear.number);
  if (one_gear_chosen) throw OptionsError("gear", "B has no gear " + std::to_string(a.gear.number) + " (A has it); B has " + known);
  throw cases::CaseError({{b.source, "gears", "B has no gear " + std::to_string(a.gear.number) + " (A has it); B has " + known +
                                                   "; compare a gear both hold"}});
}

} // namespace

std::optional<OptionsError> CompareOptions::problem() const { return oil_temperatures_problem("oil_temps_c", oil_temps_c); }

bool CompareOptions::IsValid(std::string* why) const { return is_valid(problem(), why); }

CompareResult compare(const cases::CaseSet& a, const cases::CaseSet& b, const CompareOptions& options, const RunControl& run) {
  if (const std::optional<OptionsError> p = options.problem()) throw *p;
  std::vector<double> temps_k;
  for (double t : options.oil_temps_c) temps_k.push_back(t + model::kCelsiusToKelvin);
  const std::vector<const model::Case*> a_gears = gears_of(a, options.gear);
  std::vector<const model::Case*> b_gears;
  for (const model::Case* g : a_gears) b_gears.push_back(&counterpart(b, *g, options.gear.has_value()));
  CompareResult out{a.source, b.source, std::vector<ComparedGear>(a_gears.size())};
  const std::size_t n = a_gears.size();
  std::mutex lock;
  std::size_t done = 0;
  if (run.progress) run.progress(0, 2 * n, "");
  parallel::run_parallel(2 * n, run.threads, [&](std::size_t i) {
    if (run.cancel) run.cancel->throw_if_cancelled();
    const bool second = i >= n;
    const std::size_t g = second ? i - n : i;
    (second ? out.gears[g].b : out.gears[g].a) = constraints::assess_gear(*(second ? b_gears : a_gears)[g], temps_k);
    if (run.progress) {
      std::lock_guard<std::mutex> hold(lock);
      run.progress(++done, 2 * n, "gear " + std::to_string(a_gears[g]->gear.number) + " of " + (second ? "B" : "A") + " done");
    }
  });
  for (std::size_t g = 0; g < n; ++g) {
    out.gears[g].gear = a_gears[g]->gear.number;
    out.gears[g].changed = changed_keys(out.gears[g].a.design, out.gears[g].b.design);
  }
  return out;
}

std::vector<design::DesignWindow> compare_windows(const CompareResult& r, const RunControl& run) {
  std::vector<design::DesignWindow> out(r.gears.size());
  design::WindowOptions window;
  window.coarse = kReportWindowCoarse;
  window.markers = false; // the page marks A and B, not the plane's own optimum
  const std::size_t x = design::design_variable_index("cone.angle_deg"), y = design::design_variable_index("chamfer.angle_deg");
  parallel::run_parallel(r.gears.size(), run.threads, [&](std::size_t i) {
    if (run.cancel) run.cancel->throw_if_cancelled();
    const ComparedGear& g = r.gears[i];
    out[i] = design::design_window(g.a.design, x, y, window);
    design::WindowMarker b;
    const model::DesignVariableInfo &vx = model::design_variables()[x], &vy = model::design_variables()[y];
    b.at = {model::value_si(g.b.design, vx.id) / vx.si_per_unit, model::value_si(g.b.design, vy.id) / vy.si_per_unit};
    b.feasible = g.b.feasible;
    b.time_s = g.b.engagement_time_s;
    out[i].compared = b;
    out[i].compared_label = "B";
    out[i].design_label = "A";
  });
  return out;
}

} // namespace syncopt::commands
