#pragma once
// A case key as a figure names it: the schema's words and unit, not the raw key, so an axis or a
// legend reads "cone half angle alpha [deg]" wherever the key comes from (a gear's own table too).

#include <string>
#include <string_view>

namespace syncopt::report {

/// The key's meaning from the schema ("cone half angle alpha"), without the note on its default
/// after a ';'; the key itself when the schema has none.
std::string key_meaning(std::string_view key);
/// The key's unit in the file ("deg"); "" for a dimensionless or unknown key.
std::string key_unit(std::string_view key);
/// "cone half angle alpha [deg]" (no brackets when dimensionless).
std::string key_axis_label(std::string_view key);

} // namespace syncopt::report
