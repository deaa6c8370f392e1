#pragma once
// Text every writer shares: a number in its shortest round-trip form (the same bits give the same
// text on any thread, so files compare byte for byte), an RFC 4180 CSV field, a list of words.

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace syncopt::common {

/// The shortest text that reads back as the same double (0.8, not 0.80000000000000004).
inline std::string shortest_number(double v) {
  char buffer[32];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return error == std::errc() ? std::string(buffer, end) : std::to_string(v);
}

/// A number for people: 12 significant digits, which undo a unit conversion's last-bit noise
/// (60, not 59.99999999999999); for text that nothing loads back.
inline std::string readable_number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.12g", v);
  return buffer;
}

/// A CSV field: quoted, quotes doubled, when it holds a comma, a quote or a line break.
inline std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char ch : text) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

/// A TOML basic string with its quotes: the backslash, the quote and every control character
/// escaped (TOML forbids them raw), so any text a user gave loads back as itself.
inline std::string toml_string(std::string_view text) {
  static const char* const kHex = "0123456789ABCDEF";
  std::string out = "\"";
  for (const char ch : text) {
    const auto u = static_cast<unsigned char>(ch);
    switch (ch) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (u < 0x20 || u == 0x7F) out += std::string("\\u00") + kHex[u >> 4] + kHex[u & 0xF];
        else out += ch;
    }
  }
  return out + "\"";
}

/// Text for one comment line (of a TOML or CSV header): control characters written as escapes,
/// so a file name with a line break cannot end the comment and start a line of values.
inline std::string one_line(std::string_view text) {
  const std::string quoted = toml_string(text);
  std::string out;
  for (std::size_t i = 1; i + 1 < quoted.size(); ++i) // the escapes without the quotes; \\ and \" kept
    if (quoted[i] == '\\' && (quoted[i + 1] == '\\' || quoted[i + 1] == '"')) out += quoted[++i];
    else out += quoted[i];
  return out;
}

/// "a,b,c" with `separator` between the words.
inline std::string join(const std::vector<std::string>& words, const std::string& separator) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) out += (i ? separator : std::string()) + words[i];
  return out;
}

/// "'a', 'b', 'c'": the accepted words of a message.
inline std::string quoted_list(const std::vector<std::string>& words) {
  std::string list;
  for (const std::string& w : words) list += std::string(list.empty() ? "" : ", ") + "'" + w + "'";
  return list;
}

/// Levenshtein distance: the edits that turn one word into the other.
inline std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

/// The word a user most likely meant: the one candidate `word` begins (a key typed without its
/// unit, "cone.angle" for "cone.angle_deg"), else the nearest within a few edits; "" if none.
inline std::string likely_meant(std::string_view word, const std::vector<std::string>& candidates) {
  std::string begun;
  int begun_count = 0;
  for (const std::string& c : candidates)
    if (c.size() > word.size() && c.compare(0, word.size(), word) == 0 && c != begun) begun = c, ++begun_count;
  if (begun_count == 1 && word.size() >= 3) return begun;
  std::string best;
  std::size_t best_distance = std::string::npos;
  for (const std::string& c : candidates)
    if (const std::size_t d = edit_distance(word, c); d < best_distance) best_distance = d, best = c;
  return best_distance <= std::max<std::size_t>(3, word.size() / 4) ? best : "";
}

} // namespace syncopt::common
