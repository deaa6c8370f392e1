#include "syncopt/cases/case_writer.hpp"

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <sstream>

#include "syncopt/common/text.hpp"
#include "syncopt/cases/case_schema.hpp"
#include "syncopt/model/oil.hpp"

namespace syncopt::cases {
namespace {

std::string section_of(const KeySpec& k) { return std::string(k.path.substr(0, k.path.find('.'))); }
std::string key_of(const KeySpec& k) { return std::string(k.path.substr(k.path.find('.') + 1)); }

// 12 significant digits undo the unit conversion's last-bit noise (60 deg, not 59.99999999999999).
double rounded(double v, int digits = 12) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
  return std::strtod(buffer, nullptr);
}

// The value of one key in file units; null when an optional value is not given. `exact`: every
// bit kept (a written case must load back to the same design, on a constraint boundary too),
// in the 12-digit rounding where that loads back to the same SI bits (60, not
// 59.99999999999999), else in full; otherwise rounded for people.
nlohmann::json file_value(const KeySpec& k, model::Case& c, bool exact = false) {
  auto exact_or_rounded = [&](double si) {
    const double file = (si - k.offset) / k.scale;
    if (!exact) return rounded(file);
    const double short_form = rounded(file);
    return short_form * k.scale + k.offset == si ? short_form : file;
  };
  switch (k.kind) {
    case ValueKind::Text: return k.text_of(c);
    case ValueKind::Boolean: return k.flag(c);
    case ValueKind::NumberList: {
      nlohmann::json list = nlohmann::json::array();
      for (double si : k.numbers(c)) list.push_back(exact_or_rounded(si));
      return list;
    }
    case ValueKind::Integer: return k.integer(c);
    case ValueKind::Number: {
      const std::optional<double> si = k.si(c);
      if (!si) return nullptr;
      return exact_or_rounded(*si);
    }
  }
  return nullptr;
}

// The shortest text that reads back as the same double (0.8, not 0.80000000000000004).
std::string toml_number(double v) {
  std::string s = common::shortest_number(v);
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

} // namespace

nlohmann::json case_to_json(const model::Case& original) {
  model::Case c = original; // the field accessors hand out references
  nlohmann::json out = nlohmann::json::object();
  for (const KeySpec& k : case_schema()) {
    if (section_of(k) == "case") continue;
    out[section_of(k)][key_of(k)] = file_value(k, c);
  }
  const model::OilState oil = model::oil_state(c.oil, c.oil.temperature_k);
  // Read by people (nothing loads them back): 13 digits, 35 mm^2/s rather than
  // 34.999999999999815: the viscosity law's rounding, not a property of the oil.
  out["derived"] = {
      {"max_sleeve_force_n", rounded(c.actuator.design_force_n(), 13)},
      {"hydraulic_force_limit_n", rounded(c.actuator.hydraulic_force_limit_n(), 13)},
      {"piston_area_mm2", rounded(c.actuator.piston_area_m2() * 1e6, 13)},
      {"oil_density_kg_m3", rounded(oil.density_kg_m3, 13)},
      {"oil_kinematic_viscosity_mm2_s", rounded(oil.kinematic_viscosity_m2_s * 1e6, 13)},
      {"oil_dynamic_viscosity_mpa_s", rounded(oil.dynamic_viscosity_pa_s * 1e3, 13)},
      {"radius_ratio", rounded(c.chamfer.pitch_radius_m / c.cone.mean_radius_m, 13)},
  };
  return out;
}

nlohmann::json case_set_to_json(const CaseSet& set) {
  nlohmann::json gears = nlohmann::json::array();
  for (const model::Case& c : set.gears) gears.push_back(case_to_json(c));
  return {{"source", set.source}, {"name", set.name}, {"default_gear", set.default_gear}, {"gears", gears}};
}

std::string case_to_toml(const model::Case& original) {
  model::Case c = original;
  std::ostringstream os;
  std::string section;
  for (const KeySpec& k : case_schema()) {
    const nlohmann::json v = file_value(k, c, true);
    if (v.is_null() || (v.is_string() && v.get<std::string>().empty()) || (v.is_array() && v.empty())) continue;
    if (section_of(k) != section) {
      section = section_of(k);
      os << (os.tellp() > 0 ? "\n" : "") << "[" << section << "]\n";
    }
    os << key_of(k) << " = ";
    if (v.is_string()) os << common::toml_string(v.get<std::string>());
    else if (v.is_boolean()) os << (v.get<bool>() ? "true" : "false");
    else if (v.is_array()) {
      os << "[";
      for (std::size_t i = 0; i < v.size(); ++i) os << (i ? ", " : "") << toml_number(v[i].get<double>());
      os << "]";
    } else if (v.is_number_integer()) os << v.get<int>();
    else os << toml_number(v.get<double>());
    os << "\n";
  }
  return os.str();
}

std::string case_to_text(const model::Case& original) {
  model::Case c = original;
  std::ostringstream os;
  std::string section;
  for (const KeySpec& k : case_schema()) {
    if (section_of(k) == "case") continue;
    if (section_of(k) != section) {
      section = section_of(k);
      os << "[" << section << "]\n";
    }
    const nlohmann::json v = file_value(k, c);
    std::string value = v.is_null() ? "(not given)" : v.is_string() ? v.get<std::string>() : v.dump();
    if (v.is_number_float()) {
      std::ostringstream num;
      num << v.get<double>();
      value = num.str();
    }
    if (!v.is_null() && !k.unit.empty()) value += " " + std::string(k.unit);
    os << "  " << std::left << std::setw(28) << key_of(k) << " " << std::setw(16) << value << "  " << k.meaning << "\n";
  }
  const nlohmann::json derived = case_to_json(c)["derived"];
  os << "[derived]\n";
  for (auto& [key, value] : derived.items()) {
    std::ostringstream num;
    num << value.get<double>();
    os << "  " << std::left << std::setw(28) << key << " " << num.str() << "\n";
  }
  return os.str();
}

} // namespace syncopt::cases
