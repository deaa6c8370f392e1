#pragma once
// The one description of every case-file key: its path, type, unit, accepted range, SI
// conversion and the struct field it fills. The loader, the JSON and TOML writers and the
// README all read this table, so a key exists in exactly one place.

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "syncopt/model/parameters.hpp"

namespace syncopt::cases {

enum class ValueKind { Number, Integer, Text, Boolean, NumberList };

struct KeySpec {
  std::string_view path;   ///< "cone.angle_deg": section, then key with its unit
  ValueKind kind = ValueKind::Number;
  std::string_view unit;   ///< unit in the file, as printed in messages ("" if dimensionless)
  double min = 0, max = 0; ///< accepted range in file units (numbers and integers)
  bool min_open = false, max_open = false;
  bool required = true;
  double default_value = model::kNotGiven; ///< for optional keys; NaN: no default, stays not given
  double scale = 1, offset = 0;            ///< SI value = file value * scale + offset
  std::vector<std::string_view> choices;   ///< accepted texts (Text)
  double& (*number)(model::Case&) = nullptr;
  std::optional<double>& (*optional_number)(model::Case&) = nullptr; ///< a Number that may be absent
  int& (*integer)(model::Case&) = nullptr;
  std::string& (*text)(model::Case&) = nullptr;                       ///< free Text (no choices)
  std::function<std::size_t(model::Case&)> choice_get;               ///< Text with choices: the enum's index
  std::function<void(model::Case&, std::size_t)> choice_set;
  bool& (*flag)(model::Case&) = nullptr;
  std::vector<double>& (*numbers)(model::Case&) = nullptr; ///< NumberList: each element in [min, max]
  bool integral = false;                                   ///< NumberList elements must be whole numbers
  std::string_view meaning; ///< one line, for messages and `case check`

  /// A number in file units inside the accepted range (finite, the ends as min_open/max_open say).
  bool accepts(double file_value) const;
  /// Number keys: the field's SI value (nothing: an optional number not given), and writing it.
  std::optional<double> si(model::Case& c) const;
  void set_si(model::Case& c, double si) const;
  /// Text keys: the value as the file spells it, and setting it from that spelling (false: not
  /// one of the choices).
  std::string text_of(model::Case& c) const;
  bool set_text(model::Case& c, std::string_view value) const;
};

/// Every key a gear's case may hold, in file order.
const std::vector<KeySpec>& case_schema();

/// The key at `path`, or nullptr.
const KeySpec* find_key(std::string_view path);

/// "[1, 45] deg", "(0, 1)", "one of constant".
std::string accepted_range(const KeySpec& spec);

} // namespace syncopt::cases
