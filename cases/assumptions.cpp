#include "syncopt/cases/assumptions.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace syncopt::cases {
namespace {

std::string trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return "";
  const auto last = s.find_last_not_of(" \t\r");
  return std::string(s.substr(first, last - first + 1));
}

// The comment of a line: from the first '#' outside a string.
std::size_t comment_start(std::string_view line) {
  char quote = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (quote) {
      if (ch == '\\' && quote == '"') ++i;
      else if (ch == quote) quote = 0;
    } else if (ch == '"' || ch == '\'') {
      quote = ch;
    } else if (ch == '#') {
      return i;
    }
  }
  return std::string_view::npos;
}

bool says_assumed(const std::string& comment) { return comment.find("assumed") != std::string::npos; }

} // namespace

std::vector<AssumedValue> assumed_values(std::string_view toml_text) {
  std::vector<AssumedValue> out;
  std::istringstream in{std::string(toml_text)};
  std::string line, table, table_reason;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::size_t hash = comment_start(line);
    const std::string code = trim(std::string_view(line).substr(0, hash));
    const std::string comment = hash == std::string::npos ? "" : trim(std::string_view(line).substr(hash + 1));
    if (code.empty()) continue;
    if (code.front() == '[') { // [table] or [[array]]
      table = trim(code.substr(code.find_first_not_of('['), code.find(']') - code.find_first_not_of('[')));
      table_reason = says_assumed(comment) ? comment : "";
      continue;
    }
    const std::size_t eq = code.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = trim(std::string_view(code).substr(0, eq));
    const std::string reason = says_assumed(comment) ? comment : table_reason;
    if (reason.empty()) continue;
    out.push_back({table.empty() ? key : table + "." + key, trim(std::string_view(code).substr(eq + 1)), reason, number});
  }
  return out;
}

std::vector<AssumedValue> assumed_values_of_file(const std::string& path) {
  auto read = [](const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  };
  const std::string text = read(path);
  std::vector<AssumedValue> out;
  // case.base = "file": the base's marks first.
  std::istringstream lines(text);
  std::string line, table;
  while (std::getline(lines, line)) {
    const std::string code = trim(std::string_view(line).substr(0, comment_start(line)));
    if (!code.empty() && code.front() == '[') table = trim(code.substr(1, code.find(']') - 1));
    const std::size_t eq = code.find('=');
    if (table == "case" && eq != std::string::npos && trim(std::string_view(code).substr(0, eq)) == "base") {
      std::string name = trim(std::string_view(code).substr(eq + 1));
      if (name.size() >= 2 && (name.front() == '"' || name.front() == '\'')) name = name.substr(1, name.size() - 2);
      const std::filesystem::path base = std::filesystem::path(path).parent_path() / name;
      for (AssumedValue v : assumed_values(read(base))) {
        v.reason = base.filename().string() + ": " + v.reason;
        out.push_back(v);
      }
      break;
    }
  }
  std::map<std::string, std::size_t> at;
  for (std::size_t i = 0; i < out.size(); ++i) at[out[i].key] = i;
  for (const AssumedValue& v : assumed_values(text)) {
    if (auto it = at.find(v.key); it != at.end()) out[it->second] = v;
    else out.push_back(v);
  }
  return out;
}

} // namespace syncopt::cases
