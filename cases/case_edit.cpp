#include "syncopt/cases/case_edit.hpp"

#include <algorithm>
#include <map>
#include <sstream>

#include <toml++/toml.h>

#include "syncopt/common/input_error.hpp"

namespace syncopt::cases {
namespace {

struct Line {
  std::string text;
  std::string eol; ///< "\n", "\r\n" or "" (the last line of a file without a final newline)
};

std::vector<Line> split_lines(std::string_view text) {
  std::vector<Line> out;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t nl = text.find('\n', start);
    if (nl == std::string_view::npos) {
      out.push_back({std::string(text.substr(start)), ""});
      break;
    }
    const bool cr = nl > start && text[nl - 1] == '\r';
    out.push_back({std::string(text.substr(start, nl - start - (cr ? 1 : 0))), cr ? "\r\n" : "\n"});
    start = nl + 1;
  }
  return out;
}

std::string trimmed(std::string_view s) {
  const std::size_t b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return "";
  const std::size_t e = s.find_last_not_of(" \t");
  return std::string(s.substr(b, e - b + 1));
}

bool holds_no_key(const std::string& line) {
  const std::string t = trimmed(line);
  return t.empty() || t[0] == '#';
}

// toml++ counts columns in code points; the text is edited in bytes.
std::size_t byte_offset(const std::string& line, std::size_t column_1based) {
  std::size_t points = 1, i = 0;
  while (i < line.size() && points < column_1based) {
    ++i;
    while (i < line.size() && (static_cast<unsigned char>(line[i]) & 0xC0) == 0x80) ++i; // continuation bytes
    ++points;
  }
  return i;
}

struct Header {
  std::string name; ///< "gears.4", as a path
  std::size_t line = 0;
};

// The [table] headers of the file, each checked against the parsed document (a line inside a
// multi-line array that looks like one is not).
std::vector<Header> headers_of(const std::vector<Line>& lines, const toml::table& root) {
  std::vector<Header> out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string t = trimmed(lines[i].text);
    if (t.size() < 3 || t[0] != '[' || t[1] == '[') continue;
    const std::size_t close = t.find(']');
    if (close == std::string::npos) continue;
    std::string name;
    for (char ch : t.substr(1, close - 1))
      if (ch != ' ' && ch != '\t' && ch != '"' && ch != '\'') name += ch;
    const toml::node* n = root.at_path(name).node();
    if (n && n->is_table() && n->source().begin.line == i + 1) out.push_back({name, i});
  }
  return out;
}

struct Replacement {
  std::size_t first = 0, last = 0;  ///< lines (0-based) the value spans
  std::size_t begin = 0, end = 0;   ///< bytes: in the first line, and in the last line (exclusive)
  std::string value;
};

// The value put where the old one was; a comment after it stays in its column where it fits.
std::string replaced_line(const std::vector<Line>& lines, const Replacement& r) {
  const std::string& first = lines[r.first].text;
  const std::string& last = lines[r.last].text;
  const std::string after = last.substr(r.end);
  const std::size_t hash = after.find('#');
  const std::size_t old_width = r.first == r.last ? r.end - r.begin : std::string::npos;
  if (hash != std::string::npos && hash > 0 && trimmed(after.substr(0, hash)).empty() && old_width != std::string::npos) {
    const long gap = static_cast<long>(hash) - (static_cast<long>(r.value.size()) - static_cast<long>(old_width));
    return first.substr(0, r.begin) + r.value + std::string(static_cast<std::size_t>(std::max(1L, gap)), ' ') + after.substr(hash);
  }
  return first.substr(0, r.begin) + r.value + after;
}

} // namespace

EditedText edit_case_text(std::string_view text, const std::string& source_name, const std::vector<KeyChange>& changes) {
  toml::table root;
  try {
    root = toml::parse(text, std::string_view(source_name));
  } catch (const toml::parse_error& e) {
    throw common::InputError("case", source_name + " is not TOML: " + std::string(e.description()));
  }
  std::vector<Line> lines = split_lines(text);
  const std::vector<Header> headers = headers_of(lines, root);
  const std::string eol = lines.empty() || lines.front().eol.empty() ? "\n" : lines.front().eol;

  std::vector<Replacement> replacements;
  std::map<std::size_t, std::vector<std::string>> inserted; // after an old line (0-based)
  std::vector<std::string> appended;                        // new tables at the end
  auto replace_at = [&](const toml::node& n, const std::string& value) {
    const toml::source_region& s = n.source();
    Replacement r;
    r.first = s.begin.line - 1;
    r.last = s.end.line - 1;
    r.begin = byte_offset(lines[r.first].text, s.begin.column);
    r.end = byte_offset(lines[r.last].text, s.end.column);
    r.value = value;
    replacements.push_back(r);
  };
  auto sets_value = [&](const std::string& path) -> const toml::node* {
    const toml::node* n = root.at_path(path).node();
    return n && !n->is_table() ? n : nullptr;
  };

  for (const KeyChange& c : changes) {
    const std::string full = c.table.empty() ? c.key : c.table + "." + c.key;
    if (const toml::node* n = sets_value(full)) {
      replace_at(*n, c.value);
    } else {
      // The deepest header that holds the key: [gears.4.cone] before [gears.4]; for the top level
      // any header the key starts with.
      const Header* best = nullptr;
      for (const Header& h : headers) {
        const bool within = c.table.empty() || h.name == c.table || h.name.rfind(c.table + ".", 0) == 0;
        if (within && full.rfind(h.name + ".", 0) == 0 && (!best || h.name.size() > best->name.size())) best = &h;
      }
      const std::string note = c.note.empty() ? "" : "   # " + c.note;
      if (best) {
        std::size_t end = lines.size();
        for (const Header& h : headers)
          if (h.line > best->line) end = std::min(end, h.line);
        std::size_t at = best->line;
        for (std::size_t i = best->line + 1; i < end; ++i)
          if (!holds_no_key(lines[i].text)) at = i;
        inserted[at].push_back(full.substr(best->name.size() + 1) + " = " + c.value + note);
      } else if (c.table.empty() && c.key.find('.') != std::string::npos && !root.contains(c.key.substr(0, c.key.find('.')))) {
        const std::string section = c.key.substr(0, c.key.find('.'));
        appended.push_back("[" + section + "]");
        appended.push_back(c.key.substr(section.size() + 1) + " = " + c.value + note);
      } else {
        throw common::InputError("case", source_name + " defines " + (c.table.empty() ? c.key.substr(0, c.key.find('.')) : c.table) +
                                             " without a [table] header of its own: add " + full + " by hand");
      }
    }
    // A value for every gear beats each gear's and synchroniser's own: the file must say the same.
    if (c.table.empty())
      for (const char* group : {"gears", "synchronisers"})
        if (const toml::table* t = root[group].as_table())
          for (auto&& [name, node] : *t)
            if (const toml::node* own = sets_value(std::string(group) + "." + std::string(name.str()) + "." + c.key)) replace_at(*own, c.value);
  }
  if (!appended.empty()) {
    std::vector<std::string>& tail = inserted[lines.empty() ? 0 : lines.size() - 1];
    tail.emplace_back("");
    tail.insert(tail.end(), appended.begin(), appended.end());
  }

  // Replacements from the last to the first, so each one's lines are still the old ones.
  std::sort(replacements.begin(), replacements.end(),
            [](const Replacement& a, const Replacement& b) { return a.first != b.first ? a.first > b.first : a.begin > b.begin; });
  std::map<std::size_t, std::pair<std::size_t, std::string>> spans; // first old line -> (last, new text)
  std::vector<Line> work = lines;
  for (const Replacement& r : replacements) {
    std::string line = replaced_line(work, r);
    std::size_t last = r.last;
    if (auto it = spans.find(r.first); it != spans.end()) last = std::max(last, it->second.first);
    work[r.first].text = line;
    spans[r.first] = {last, line};
  }

  EditedText out;
  std::vector<Line> result;
  auto add_inserted = [&](std::size_t after_old) {
    auto it = inserted.find(after_old);
    if (it == inserted.end()) return;
    if (!result.empty() && result.back().eol.empty()) result.back().eol = eol;
    EditHunk h;
    h.old_line = static_cast<int>(after_old) + 1;
    h.new_line = static_cast<int>(result.size()) + 1;
    for (const std::string& s : it->second) {
      result.push_back({s, eol});
      h.added.push_back(s);
    }
    h.new_count = static_cast<int>(h.added.size());
    out.hunks.push_back(h);
  };
  if (lines.empty()) add_inserted(0);
  for (std::size_t i = 0; i < lines.size();) {
    auto it = spans.find(i);
    if (it == spans.end()) {
      result.push_back(lines[i]);
      add_inserted(i);
      ++i;
      continue;
    }
    const std::size_t last = it->second.first;
    const std::string& line = it->second.second;
    std::vector<std::string> old;
    for (std::size_t k = i; k <= last; ++k) old.push_back(lines[k].text);
    if (!(old.size() == 1 && old.front() == line)) {
      EditHunk h;
      h.old_line = static_cast<int>(i) + 1;
      h.old_count = static_cast<int>(old.size());
      h.new_line = static_cast<int>(result.size()) + 1;
      h.new_count = 1;
      h.removed = old;
      h.added = {line};
      out.hunks.push_back(h);
    }
    result.push_back({line, lines[last].eol});
    for (std::size_t k = i; k <= last; ++k) add_inserted(k);
    i = last + 1;
  }
  for (const Line& l : result) out.text += l.text + l.eol;
  return out;
}

std::string unified_diff(const EditedText& edited, const std::string& from_name, const std::string& to_name) {
  std::ostringstream os;
  os << "--- " << from_name << "\n+++ " << to_name << "\n";
  auto range = [](int line, int count) { return count == 1 ? std::to_string(line) : std::to_string(line) + "," + std::to_string(count); };
  for (const EditHunk& h : edited.hunks) {
    os << "@@ -" << range(h.old_line, h.old_count) << " +" << range(h.new_line, h.new_count) << " @@\n";
    for (const std::string& s : h.removed) os << "-" << s << "\n";
    for (const std::string& s : h.added) os << "+" << s << "\n";
  }
  return os.str();
}

} // namespace syncopt::cases
