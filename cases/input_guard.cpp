#include "syncopt/cases/input_guard.hpp"

#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

namespace syncopt::cases {

FileText read_case_text(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status))
    return {"", "cannot read the case file " + path.string() + ": " + (ec ? ec.message() : std::string("no such file"))};
  if (fs::is_directory(status)) return {"", path.string() + " is a directory, not a case file"};
  if (!fs::is_regular_file(status))
    return {"", path.string() + " is not a regular file (a FIFO, device or socket); give a case file (TOML)"};
  const auto size = fs::file_size(path, ec);
  if (!ec && size > kMaxCaseBytes)
    return {"", path.string() + " is " + std::to_string(size) + " bytes; a case file may have at most " +
                    std::to_string(kMaxCaseBytes) + " (16 MiB)"};
  std::ifstream in(path, std::ios::binary);
  if (!in) return {"", "cannot read the case file " + path.string() + ": " + std::strerror(errno)};
  // In chunks, so that a file which grows while it is read still stops at the limit.
  FileText out;
  char chunk[1 << 16];
  while (in && out.text.size() <= kMaxCaseBytes) {
    in.read(chunk, sizeof chunk);
    out.text.append(chunk, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) return {"", "cannot read the case file " + path.string() + ": " + std::strerror(errno)};
  if (out.text.size() > kMaxCaseBytes) // it grew while we read it
    return {"", path.string() + " has more than " + std::to_string(kMaxCaseBytes) + " bytes (16 MiB), the limit of a case file"};
  return out;
}

namespace {

bool digits(const std::string& s, std::size_t& i) {
  const std::size_t from = i;
  while (i < s.size() && (std::isdigit(static_cast<unsigned char>(s[i])) || s[i] == '_')) ++i;
  return i > from;
}

// [+-]digits.digits[(e|E)[+-]digits]: a float, whose one dot is no key level.
bool is_float(const std::string& s) {
  std::size_t i = (!s.empty() && (s[0] == '+' || s[0] == '-')) ? 1 : 0;
  if (!digits(s, i) || i >= s.size() || s[i++] != '.' || !digits(s, i)) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (!digits(s, i)) return false;
  }
  return i == s.size();
}

// A bare token's dots that make key levels.
int key_dots(const std::string& token) {
  if (token.find('.') == std::string::npos || is_float(token)) return 0;
  int dots = 0;
  for (char ch : token) dots += ch == '.';
  return dots;
}

bool bare(char ch) {
  return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '+' || ch == '.' || ch == ':';
}

} // namespace

std::optional<std::string> nesting_problem(std::string_view text) {
  int line = 1, depth = 0, dots = 0;
  std::string token;
  auto flush = [&] {
    dots += key_dots(token);
    token.clear();
  };
  auto too_deep = [&](const char* what) {
    return "line " + std::to_string(line) + ": " + what + " nest deeper than " + std::to_string(kMaxNesting) + " levels";
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (ch == '"' || ch == '\'') { // skip a string; a multi-line one may span lines
      flush();
      const bool triple = text.substr(i, 3) == std::string(3, ch);
      const std::size_t open = triple ? 3 : 1;
      std::size_t j = i + open;
      for (; j < text.size(); ++j) {
        if (ch == '"' && text[j] == '\\') {
          ++j;
          continue;
        }
        if (text[j] == '\n') {
          if (!triple) break;
          ++line;
        }
        if (text[j] == ch && (!triple || text.substr(j, 3) == std::string(3, ch))) break;
      }
      i = j + (triple ? 2 : 0);
      if (i < text.size() && text[i] == '\n') {
        ++line;
        dots = 0;
      }
      continue;
    }
    if (ch == '#') {
      flush();
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
      continue;
    }
    if (bare(ch)) {
      token += ch;
      continue;
    }
    flush();
    if (dots > kMaxNesting) return too_deep("dotted keys");
    if (ch == '[' || ch == '{') {
      if (++depth > kMaxNesting) return too_deep("arrays or tables");
    } else if (ch == ']' || ch == '}') {
      depth = depth > 0 ? depth - 1 : 0;
    } else if (ch == '\n') {
      ++line;
      dots = 0;
    }
  }
  flush();
  if (dots > kMaxNesting) return too_deep("dotted keys");
  return std::nullopt;
}

} // namespace syncopt::cases
