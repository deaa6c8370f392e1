#pragma once
// Text every writer shares: a number in its shortest round-trip form (the same bits give the same
// text on any thread, so files compare byte for byte), an RFC 4180 CSV field, a list of words.

#include <charconv>
#include <string>
#include <system_error>
#include <vector>

namespace syncopt::common {

/// The shortest text that reads back as the same double (0.8, not 0.80000000000000004).
inline std::string shortest_number(double v) {
  char buffer[32];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return error == std::errc() ? std::string(buffer, end) : std::to_string(v);
}

/// A CSV field: quoted, quotes doubled, when it holds a comma, a quote or a line break.
inline std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char ch : text) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

/// "'a', 'b', 'c'": the accepted words of a message.
inline std::string quoted_list(const std::vector<std::string>& words) {
  std::string list;
  for (const std::string& w : words) list += std::string(list.empty() ? "" : ", ") + "'" + w + "'";
  return list;
}

} // namespace syncopt::common
