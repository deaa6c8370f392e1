// `syncopt check --compare A B`: two variants of a design side by side, gear by gear: verdicts,
// engagement times, every constraint's margin and its change, and the case keys that differ.

#include <algorithm>
#include <cmath>
#include <map>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "apps/commands.hpp"
#include "apps/progress.hpp"
#include "cases/case_writer.hpp"
#include "model/oil.hpp"
#include "parallel/work_pool.hpp"

namespace syncopt::apps {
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

std::string shown(const nlohmann::json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

std::string percent(double margin) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(1) << margin * 100 << " %";
  return os.str();
}

} // namespace

int run_check_compare(const CommonOptions& options, const std::string& gear_choice, const std::vector<double>& oil_temps_c,
                      const std::string& a_path, const std::string& b_path) {
  CommonOptions a_options = options, b_options = options;
  a_options.case_path = a_path;
  b_options.case_path = b_path;
  const cases::CaseSet a_set = load_cases(a_options), b_set = load_cases(b_options);
  std::vector<double> temps_k;
  for (double t : oil_temps_c) temps_k.push_back(t + model::kCelsiusToKelvin);
  const std::vector<const model::Case*> a_gears = selected_gears(a_set, gear_choice);
  std::vector<const model::Case*> b_gears;
  for (const model::Case* a : a_gears) {
    // A gear of A that B lacks: said of B, whether --gear named it or not (not "--gear: ...").
    const auto in_b = std::find_if(b_set.gears.begin(), b_set.gears.end(), [&](const model::Case& b) { return b.gear.number == a->gear.number; });
    if (in_b == b_set.gears.end()) {
      std::string known;
      for (const model::Case& b : b_set.gears) known += (known.empty() ? "" : ", ") + std::to_string(b.gear.number);
      throw cases::CaseError({{b_set.source, gear_choice.empty() || gear_choice == "all" ? "gears" : "--gear",
                               "B has no gear " + std::to_string(a->gear.number) + " (A has it); B has " + known +
                                   (gear_choice.empty() || gear_choice == "all" ? "; compare one gear with --gear N" : "")}});
    }
    b_gears.push_back(&*in_b);
  }
  std::vector<constraints::GearAssessment> a_all(a_gears.size()), b_all(b_gears.size());
  {
    Progress bar(options, "check --compare", 2 * a_gears.size(), "gears assessed");
    parallel::run_parallel(2 * a_gears.size(), options.threads, [&](std::size_t i) {
      const bool second = i >= a_gears.size();
      const std::size_t g = second ? i - a_gears.size() : i;
      (second ? b_all : a_all)[g] = constraints::assess_gear(*(second ? b_gears : a_gears)[g], temps_k);
      bar.advance(1, "gear " + std::to_string(a_gears[g]->gear.number) + " of " + (second ? "B" : "A") + " done");
    });
  }

  nlohmann::json gears = nlohmann::json::array();
  std::ostringstream text;
  text << "check --compare: A = " << a_set.source << ", B = " << b_set.source << "\n";
  for (std::size_t g = 0; g < a_all.size(); ++g) {
    const constraints::GearAssessment &a = a_all[g], &b = b_all[g];
    nlohmann::json constraints = nlohmann::json::array();
    text << "\ngear " << a.design.gear.number << ": A " << (a.feasible ? "feasible" : "INFEASIBLE") << ", B "
         << (b.feasible ? "feasible" : "INFEASIBLE");
    if (a.engagement_time_s && b.engagement_time_s)
      text << std::fixed << std::setprecision(1) << "; engagement " << *a.engagement_time_s * 1e3 << " ms -> " << *b.engagement_time_s * 1e3
           << " ms (" << std::showpos << (*b.engagement_time_s - *a.engagement_time_s) * 1e3 << std::noshowpos << " ms)";
    text << "\n  " << std::left << std::setw(16) << "constraint" << std::right << std::setw(11) << "margin A" << std::setw(11)
         << "margin B" << std::setw(12) << "B - A" << "\n";
    for (std::size_t k = 0; k < a.constraints.size() && k < b.constraints.size(); ++k) {
      const constraints::ConstraintResult &ra = a.constraints[k], &rb = b.constraints[k];
      const double change = rb.margin - ra.margin;
      constraints.push_back({{"name", ra.name}, {"margin_a", ra.margin}, {"margin_b", rb.margin}, {"difference", change},
                             {"satisfied_a", ra.satisfied()}, {"satisfied_b", rb.satisfied()}});
      std::ostringstream diff;
      diff << std::fixed << std::setprecision(1) << std::showpos << change * 100 << " pp";
      text << "  " << std::left << std::setw(16) << ra.name << std::right << std::setw(11) << percent(ra.margin) << std::setw(11)
           << percent(rb.margin) << std::setw(12) << diff.str() << (ra.satisfied() != rb.satisfied() ? (rb.satisfied() ? "  restored" : "  broken") : "")
           << "\n";
    }
    nlohmann::json changed = nlohmann::json::array();
    const auto ka = flat_keys(a.design), kb = flat_keys(b.design);
    for (const auto& [key, va] : ka) {
      const auto it = kb.find(key);
      if (it != kb.end() && it->second == va) continue;
      const nlohmann::json vb = it == kb.end() ? nlohmann::json(nullptr) : it->second;
      changed.push_back({{"key", key}, {"a", va}, {"b", vb}});
    }
    for (const auto& [key, vb] : kb)
      if (!ka.count(key)) changed.push_back({{"key", key}, {"a", nullptr}, {"b", vb}});
    text << "  what differs (" << changed.size() << (changed.size() == 1 ? " key" : " keys") << ")" << (changed.empty() ? "" : ":");
    for (const auto& c : changed) text << "\n    " << c["key"].get<std::string>() << ": " << shown(c["a"]) << " -> " << shown(c["b"]);
    text << "\n";
    gears.push_back({{"gear", a.design.gear.number},
                     {"a", {{"feasible", a.feasible}, {"engagement_time_s", number_or_null(a.engagement_time_s)}}},
                     {"b", {{"feasible", b.feasible}, {"engagement_time_s", number_or_null(b.engagement_time_s)}}},
                     {"constraints", constraints},
                     {"changed", changed}});
  }
  nlohmann::json json = {{"a", a_set.source}, {"b", b_set.source}, {"gears", gears}};
  json["provenance_a"] = with_provenance(nlohmann::json::object(), a_set)["provenance"];
  json = with_provenance(std::move(json), b_set);
  if (options.json) std::cout << json.dump(2) << "\n";
  else std::cout << text.str();
  if (!options.out_dir.empty()) {
    OutputFiles files(options.out_dir);
    files.add("compare.json", json.dump(2) + "\n");
    files.add("compare.txt", text.str());
    say_written(files.commit(), options);
  }
  return kSuccess;
}

} // namespace syncopt::apps
