#include "syncopt/report/key_words.hpp"

#include "syncopt/cases/case_schema.hpp"

namespace syncopt::report {

namespace {

// "gears.4.cone.angle_deg" is the schema's "cone.angle_deg".
const cases::KeySpec* spec_of(std::string_view key) {
  if (key.rfind("gears.", 0) == 0)
    if (const auto dot = key.find('.', 6); dot != std::string_view::npos) key = key.substr(dot + 1);
  return cases::find_key(key);
}

} // namespace

std::string key_meaning(std::string_view key) {
  const cases::KeySpec* spec = spec_of(key);
  if (!spec || spec->meaning.empty()) return std::string(key);
  // What follows a ';' says where a default comes from, not what the value is.
  return std::string(spec->meaning.substr(0, spec->meaning.find(';')));
}

std::string key_unit(std::string_view key) {
  const cases::KeySpec* spec = spec_of(key);
  return spec ? std::string(spec->unit) : std::string();
}

std::string key_axis_label(std::string_view key) {
  const std::string unit = key_unit(key);
  return key_meaning(key) + (unit.empty() ? "" : " [" + unit + "]");
}

} // namespace syncopt::report
