#pragma once
// The values a case file marks as assumed: a key whose comment says "assumed", or every key of a
// table whose header comment does. A design review asks for these first; the report lists them.

#include <string>
#include <string_view>
#include <vector>

namespace syncopt::cases {

struct AssumedValue {
  std::string key;    ///< dotted path as in --set: "actuator.supply_pressure_bar", "gears.1.cone.count"
  std::string value;  ///< as written in the file
  std::string reason; ///< the comment, without '#'
  int line = 0;       ///< 1-based line in the file
};

/// Scans TOML text line by line (tables, dotted keys, `key = value  # comment`); text the
/// loader accepted, so malformed lines are only skipped here.
std::vector<AssumedValue> assumed_values(std::string_view toml_text);

/// The same for a case file and its `case.base` file (the base's first, each key once, the file's
/// own marking winning); a file that cannot be read adds nothing. `key` of a base's value is
/// prefixed "<base file name>: " in `reason`.
std::vector<AssumedValue> assumed_values_of_file(const std::string& path);

} // namespace syncopt::cases
