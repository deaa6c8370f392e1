#pragma once
// The one description of every case-file key: its path, type, unit, accepted range, SI
// conversion and the struct field it fills. The loader, the JSON and TOML writers and the
// README all read this table, so a key exists in exactly one place.

#include <string>
#include <string_view>
#include <vector>

#include "model/parameters.hpp"

namespace syncopt::cases {

enum class ValueKind { Number, Integer, Text, Boolean, NumberList };

struct KeySpec {
  std::string_view path;   ///< "cone.angle_deg": section, then key with its unit
  ValueKind kind = ValueKind::Number;
  std::string_view unit;   ///< unit in the file, as printed in messages ("" if dimensionless)
  double min = 0, max = 0; ///< accepted range in file units (numbers and integers)
  bool min_open = false, max_open = false;
  bool required = true;
  double default_value = model::kNotGiven; ///< for optional keys; NaN: stays "not given"
  double scale = 1, offset = 0;            ///< SI value = file value * scale + offset
  std::vector<std::string_view> choices;   ///< accepted texts (Text)
  double& (*number)(model::Case&) = nullptr;
  int& (*integer)(model::Case&) = nullptr;
  std::string& (*text)(model::Case&) = nullptr;
  bool& (*flag)(model::Case&) = nullptr;
  std::vector<double>& (*numbers)(model::Case&) = nullptr; ///< NumberList: each element in [min, max]
  bool integral = false;                                   ///< NumberList elements must be whole numbers
  std::string_view meaning; ///< one line, for messages and `case check`
};

/// Every key a gear's case may hold, in file order.
const std::vector<KeySpec>& case_schema();

/// The key at `path`, or nullptr.
const KeySpec* find_key(std::string_view path);

/// "[1, 45] deg", "(0, 1)", "one of constant".
std::string accepted_range(const KeySpec& spec);

} // namespace syncopt::cases
