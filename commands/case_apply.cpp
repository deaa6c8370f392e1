#include "syncopt/commands/case_apply.hpp"

#include <cctype>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

#include <toml++/toml.h>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/cases/case_schema.hpp"
#include "syncopt/cases/case_writer.hpp"
#include "syncopt/common/text.hpp"

namespace syncopt::commands {
namespace {

std::optional<std::string> read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

std::string today_utc() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[16];
  std::strftime(text, sizeof text, "%Y-%m-%d", &tm);
  return text;
}

// The value as TOML: what the user typed where it is TOML (a number, "text", true), else the
// loader's reading of it, a string.
std::string toml_value(const std::string& value) {
  try {
    const toml::table parsed = toml::parse("v = " + value, std::string_view("--set"));
    if (parsed.size() == 1 && parsed.contains("v")) return value;
  } catch (const toml::parse_error&) {
  }
  std::string out = "\"";
  for (const char ch : value) {
    if (ch == '"' || ch == '\\') out += '\\';
    if (static_cast<unsigned char>(ch) < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(ch)));
      out += escaped;
      continue;
    }
    out += ch;
  }
  return out + "\"";
}

std::string resolved_text(const nlohmann::json& v) {
  if (v.is_null()) return "absent";
  if (v.is_number()) return common::shortest_number(v.get<double>());
  return v.dump();
}

bool has_value(const toml::table& root, const std::string& path) {
  const toml::node* n = root.at_path(path).node();
  return n && !n->is_table();
}

} // namespace

std::optional<OptionsError> CaseApplyOptions::problem() const {
  if (file.empty()) return OptionsError("file", "give the case file to change");
  if (sets.empty() && !from) return OptionsError("set", "give at least one change, key.path=value, or a result to take them --from");
  if (from && from->empty()) return OptionsError("from", "an empty path");
  if (!pick.which.empty() && !from) return OptionsError("pick", "picks one of a result's answers: give the result --from");
  if (out && in_place) return OptionsError("out", "write a new file or change the case in place, not both");
  if (out && out->empty()) return OptionsError("out", "an empty path");
  if (!date.empty()) {
    bool digits = date.size() == 10 && date[4] == '-' && date[7] == '-';
    for (std::size_t i : {0, 1, 2, 3, 5, 6, 8, 9}) digits = digits && std::isdigit(static_cast<unsigned char>(date[i]));
    const int month = digits ? std::stoi(date.substr(5, 2)) : 0, day = digits ? std::stoi(date.substr(8, 2)) : 0;
    if (!digits || month < 1 || month > 12 || day < 1 || day > 31) return OptionsError("date", "'" + date + "' is not a date YYYY-MM-DD");
  }
  return std::nullopt;
}

bool CaseApplyOptions::IsValid(std::string* why) const { return is_valid(problem(), why); }

CaseApplyResult case_apply(const CaseApplyOptions& options) {
  if (const std::optional<OptionsError> p = options.problem()) throw *p;
  const std::optional<std::string> text = read_text(options.file);
  if (!text) throw OptionsError("file", "cannot read " + options.file.string());
  if (options.out) {
    std::error_code ec;
    if (std::filesystem::exists(*options.out, ec))
      throw OptionsError("out", options.out->string() + " exists: choose a new file, or change the case itself in place");
    if (std::filesystem::equivalent(*options.out, options.file, ec)) throw OptionsError("out", "is the case itself: change it in place");
  }
  const std::string source = options.file.string();
  const cases::CaseSet before = cases::load_case_text(*text, source);
  std::vector<std::string> sets;
  if (options.from) {
    // A result syncopt writes is kilobytes (a study's rows are not an answer): bounded before it is read.
    constexpr std::uintmax_t kMaxResultBytes = 16u << 20;
    std::error_code size_error;
    const std::uintmax_t bytes = std::filesystem::file_size(*options.from, size_error);
    if (!size_error && bytes > kMaxResultBytes)
      throw OptionsError("from", options.from->string() + " is " + std::to_string(bytes >> 20) + " MiB; a result's JSON is at most 16 MiB");
    const std::optional<std::string> answer = read_text(*options.from);
    if (!answer) throw OptionsError("from", "cannot read " + options.from->string());
    nlohmann::json result;
    try {
      result = nlohmann::json::parse(*answer);
    } catch (const nlohmann::json::exception&) {
      throw OptionsError("from", options.from->string() + " is not JSON");
    }
    sets = answer_sets(result, before, options.pick);
  }
  sets.insert(sets.end(), options.sets.begin(), options.sets.end());
  const cases::CaseSet meant = cases::load_case_text(*text, source, sets); // the loader's answer; CaseError: nothing written

  const toml::table root = toml::parse(*text, std::string_view(source));
  toml::table base;
  std::string base_name;
  if (const std::optional<std::string> b = root.at_path("case.base").value<std::string>()) {
    base_name = *b;
    if (const std::optional<std::string> base_text = read_text(options.file.parent_path() / *b)) base = toml::parse(*base_text, std::string_view(*b));
  }
  const std::string date = options.date.empty() ? today_utc() : options.date;

  CaseApplyResult out;
  out.source = source;
  std::vector<cases::KeyChange> changes;
  for (const std::string& set : sets) {
    AppliedChange a;
    a.set = set;
    const std::size_t eq = set.find('=');
    std::string path = set.substr(0, eq);
    a.value = toml_value(set.substr(eq + 1));
    int gear = before.default_gear;
    for (const char* group : {"gears.", "synchronisers."})
      if (path.rfind(group, 0) == 0) {
        const std::size_t dot = path.find('.', std::string_view(group).size());
        a.table = path.substr(0, dot);
        path = path.substr(dot + 1);
      }
    a.key = path;
    if (a.table.rfind("gears.", 0) == 0) gear = std::stoi(a.table.substr(6));
    if (a.table.rfind("synchronisers.", 0) == 0)
      for (const cases::Synchroniser& s : before.synchronisers)
        if ("synchronisers." + s.name == a.table) gear = s.gears.front();
    const std::size_t dot = a.key.find('.');
    const nlohmann::json resolved = cases::case_to_json(before.gear(gear));
    const std::string section = a.key.substr(0, dot), name = a.key.substr(dot + 1);
    a.was = resolved.contains(section) && resolved[section].contains(name) ? resolved_text(resolved[section][name]) : "absent";
    if (const cases::KeySpec* spec = cases::find_key(a.key); spec && !spec->unit.empty() && a.was != "absent") a.was += " " + std::string(spec->unit);
    const std::string full = a.table.empty() ? a.key : a.table + "." + a.key;
    if (!has_value(root, full)) {
      const cases::Synchroniser* sync = before.synchroniser_of(gear);
      if (!a.table.empty() && has_value(root, a.key)) a.origin = "[" + section + "]";
      else if (sync && a.table.rfind("gears.", 0) == 0 && has_value(root, "synchronisers." + sync->name + "." + a.key))
        a.origin = "[synchronisers." + sync->name + "]";
      else if (!base_name.empty() && has_value(base, a.key)) a.origin = "base " + base_name;
      else a.origin = "the default";
    }
    cases::KeyChange k{a.table, a.key, a.value, ""};
    if (!a.origin.empty()) k.note = "case apply " + date + ": was " + a.was + ", from " + a.origin;
    changes.push_back(k);
    out.changes.push_back(a);
  }
  out.edited = cases::edit_case_text(*text, source, changes);

  const std::optional<std::filesystem::path> target = options.in_place ? std::optional(options.file) : options.out;
  const std::string target_name = target ? target->string() : source;
  // The written text must load to the case the changes give the original, value for value.
  const cases::CaseSet after = cases::load_case_text(out.edited.text, target_name);
  if (cases::case_set_to_json(after)["gears"] != cases::case_set_to_json(meant)["gears"])
    throw std::logic_error("case apply: the edited " + source + " does not load to the case its changes give; nothing written");
  out.diff = cases::unified_diff(out.edited, source, target ? target_name : source + " (not written: a preview)");
  if (!target) return out;

  // Written whole or not at all: a temporary beside the target, renamed over it.
  const std::filesystem::path temporary = target->string() + ".syncopt-" + std::to_string(::getpid()) + ".tmp";
  {
    std::ofstream f(temporary, std::ios::binary | std::ios::trunc);
    f << out.edited.text;
    f.close();
    if (!f) {
      std::error_code ec;
      std::filesystem::remove(temporary, ec);
      throw OptionsError(options.in_place ? "file" : "out", "cannot write " + temporary.string());
    }
  }
  std::error_code ec;
  std::filesystem::rename(temporary, *target, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    throw OptionsError(options.in_place ? "file" : "out", "cannot write " + target_name + ": " + ec.message());
  }
  out.written = target_name;
  return out;
}

} // namespace syncopt::commands
