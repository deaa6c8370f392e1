#include "syncopt/cases/case_loader.hpp"
#include "syncopt/common/text.hpp"
#include "syncopt/cases/case_relations.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <tuple>

#include <toml++/toml.h>

#include "syncopt/cases/case_schema.hpp"
#include "syncopt/cases/input_guard.hpp"
#include "syncopt/model/envelope_weights.hpp"

namespace syncopt::cases {

std::string Diagnostic::str() const {
  std::string out = location;
  if (!key.empty()) out += ": " + key;
  return out + ": " + message;
}

namespace {

std::string join_diagnostics(const std::vector<Diagnostic>& diags) {
  std::string out;
  for (const Diagnostic& d : diags) out += (out.empty() ? "" : "\n") + d.str();
  return out;
}

// A value found in the file or on the command line, with where it came from.
struct Leaf {
  const toml::node* node = nullptr;
  std::string location;
  std::string display_path; // as the user wrote it, e.g. gears.4.cone.angle_deg
};
using Flat = std::map<std::string, Leaf, std::less<>>;

// File-level keys that are not part of a gear's case.
const KeySpec& default_gear_spec() {
  static const KeySpec spec = [] {
    KeySpec k;
    k.path = "case.default_gear";
    k.kind = ValueKind::Integer;
    k.min = 1;
    k.max = 10;
    k.required = false;
    k.meaning = "gear used when a command is given no --gear";
    return k;
  }();
  return spec;
}

const KeySpec& base_spec() {
  static const KeySpec spec = [] {
    KeySpec k;
    k.path = "case.base";
    k.kind = ValueKind::Text;
    k.required = false;
    k.meaning = "case file (relative to this one) whose sections this file overrides";
    return k;
  }();
  return spec;
}

const KeySpec* find_any_key(std::string_view path) {
  if (path == default_gear_spec().path) return &default_gear_spec();
  if (path == base_spec().path) return &base_spec();
  return find_key(path);
}

bool is_section(std::string_view path) {
  for (const KeySpec& k : case_schema())
    if (k.path.size() > path.size() && k.path.substr(0, path.size()) == path && k.path[path.size()] == '.') return true;
  return false;
}

std::string did_you_mean(std::string_view path) {
  std::vector<std::string> candidates;
  for (const KeySpec& k : case_schema()) {
    candidates.emplace_back(k.path);
    candidates.emplace_back(k.path.substr(0, k.path.find('.')));
  }
  candidates.emplace_back(default_gear_spec().path);
  candidates.emplace_back(base_spec().path);
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  const std::string best = common::likely_meant(path, candidates);
  return best.empty() ? "" : "; did you mean '" + best + "'?";
}

template <typename Located>
std::string location_of(const std::string& file, const Located& item) {
  const auto& begin = item.source().begin;
  return file + ":" + std::to_string(begin.line) + ":" + std::to_string(begin.column);
}

std::string type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    default: return "a date/time";
  }
}

std::string shown(const toml::node& node) {
  if (const auto* s = node.as_string()) return "\"" + s->get() + "\"";
  std::ostringstream os;
  if (const auto* i = node.as_integer()) os << i->get();
  else if (const auto* f = node.as_floating_point()) os << f->get();
  else if (const auto* b = node.as_boolean()) os << (b->get() ? "true" : "false");
  else os << "<" << type_name(node).substr(type_name(node).find(' ') + 1) << ">";
  return os.str();
}

// Collects the leaves of one table into `out`, keyed by schema path.
// `handled`: the table's own keys the caller reads (the top level's [gears.N] and
// [synchronisers.NAME] tables, a synchroniser's `gears`).
void flatten(const toml::table& table, const std::string& schema_prefix, const std::string& display_prefix,
             const std::string& file, bool top_level, Flat& out, std::vector<Diagnostic>& diags,
             std::initializer_list<std::string_view> handled = {}) {
  for (auto&& [key, node] : table) {
    const std::string name(key.str());
    const std::string path = schema_prefix.empty() ? name : schema_prefix + "." + name;
    const std::string display = display_prefix + path;
    if (schema_prefix.empty() && std::find(handled.begin(), handled.end(), name) != handled.end()) continue;
    if (const toml::table* sub = node.as_table()) {
      if (const KeySpec* spec = find_any_key(path)) {
        diags.push_back({location_of(file, key), display,
                         "expected a value (" + accepted_range(*spec) + "), got a table"});
      } else if (is_section(path)) {
        flatten(*sub, path, display_prefix, file, top_level, out, diags, {});
      } else {
        diags.push_back({location_of(file, key), display, "unknown section" + did_you_mean(path)});
      }
      continue;
    }
    if (const KeySpec* spec = find_any_key(path)) {
      if (!top_level && path.rfind("case.", 0) == 0) {
        diags.push_back({location_of(file, node), display, "belongs at the top level of the file, not in a gear table"});
        continue;
      }
      (void)spec;
      out[path] = Leaf{&node, location_of(file, node), display};
    } else if (is_section(path)) {
      diags.push_back({location_of(file, node), display, "expected a table [" + path + "], got " + type_name(node)});
    } else {
      diags.push_back({location_of(file, key), display, "unknown key" + did_you_mean(path)});
    }
  }
}

// Reads one leaf into the case field its spec names. Returns false (with a diagnostic) if bad.
bool read_leaf(const KeySpec& spec, const Leaf& leaf, model::Case* target, double* number_out,
               std::vector<Diagnostic>& diags) {
  const toml::node& node = *leaf.node;
  auto fail = [&](const std::string& why) {
    diags.push_back({leaf.location, leaf.display_path, why});
    return false;
  };
  // Only a diagnostic needs the range's text: formatting it for every valid key was a third of
  // a sweep point's instructions.
  const auto range = [&spec] { return accepted_range(spec); };
  // "outside the accepted range [3, 500]", not "... range an integer in [3, 500]".
  const auto bare_range = [&spec] {
    std::string r = accepted_range(spec);
    for (const char* words : {"an integer in ", "each in "})
      if (r.rfind(words, 0) == 0) r.erase(0, std::string(words).size());
    return r;
  };
  if (spec.kind == ValueKind::Text) {
    const auto* s = node.as_string();
    if (!s) return fail("expected a string (" + range() + "), got " + type_name(node) + " " + shown(node));
    if (!spec.choices.empty() &&
        std::find(spec.choices.begin(), spec.choices.end(), std::string_view(s->get())) == spec.choices.end())
      return fail(shown(node) + " is not accepted; expected " + range());
    if (target) spec.set_text(*target, s->get());
    return true;
  }
  if (spec.kind == ValueKind::Boolean) {
    const auto* flag = node.as_boolean();
    if (!flag) return fail("expected true or false, got " + type_name(node) + " " + shown(node));
    if (target && spec.flag) spec.flag(*target) = flag->get();
    return true;
  }
  if (spec.kind == ValueKind::NumberList) {
    const auto* array = node.as_array();
    if (!array || array->empty())
      return fail("expected a non-empty array of numbers, " + range() + ", got " + type_name(node) + " " + shown(node));
    std::vector<double> values;
    bool ok = true;
    for (std::size_t i = 0; i < array->size(); ++i) {
      const toml::node& element = *array->get(i);
      const std::string item = "element " + std::to_string(i + 1) + " ";
      double x = 0;
      if (const auto* n = element.as_integer()) x = static_cast<double>(n->get());
      else if (const auto* f = element.as_floating_point()) x = f->get();
      else {
        ok = fail(item + "expected a number, got " + type_name(element) + " " + shown(element));
        continue;
      }
      if (!spec.accepts(x) || (spec.integral && x != std::floor(x))) {
        ok = fail(item + shown(element) + " is outside the accepted range " + bare_range() +
                  (spec.integral ? " (whole numbers)" : "") + " (" + std::string(spec.meaning) + ")");
        continue;
      }
      values.push_back(x * spec.scale + spec.offset);
    }
    if (ok && target && spec.numbers) spec.numbers(*target) = values;
    return ok;
  }
  double v = 0;
  if (spec.kind == ValueKind::Integer) {
    const auto* i = node.as_integer();
    if (!i) return fail("expected " + range() + ", got " + type_name(node) + " " + shown(node));
    v = static_cast<double>(i->get());
  } else {
    if (const auto* i = node.as_integer()) v = static_cast<double>(i->get());
    else if (const auto* f = node.as_floating_point()) v = f->get();
    else return fail("expected a number in " + range() + ", got " + type_name(node) + " " + shown(node));
    if (!std::isfinite(v)) return fail("value " + shown(node) + " is not a finite number; accepted " + range());
  }
  if (!spec.accepts(v))
    return fail("value " + shown(node) + (spec.unit.empty() ? "" : " " + std::string(spec.unit)) +
                " is outside the accepted range " + bare_range() + " (" + std::string(spec.meaning) + ")");
  if (number_out) *number_out = v;
  if (target) {
    if (spec.kind == ValueKind::Integer && spec.integer) spec.integer(*target) = static_cast<int>(v);
    if (spec.kind == ValueKind::Number && (spec.number || spec.optional_number)) spec.set_si(*target, v * spec.scale + spec.offset);
  }
  return true;
}

bool is_shared_key(std::string_view path) {
  const auto& keys = synchroniser_shared_keys();
  return std::find(keys.begin(), keys.end(), path) != keys.end();
}

// The vehicle's keys: one per transmission, set at the top level only.
bool is_vehicle_key(std::string_view path) { return path.rfind("vehicle.", 0) == 0; }

std::string shared_keys_text() {
  std::string out;
  for (std::string_view k : synchroniser_shared_keys()) out += (out.empty() ? "" : ", ") + std::string(k);
  return out;
}

// Parsed `--set` values are kept alive here for the leaves that point into them.
struct OverrideStore {
  std::vector<std::unique_ptr<toml::table>> tables;
  Flat all_gears;
  std::map<int, Flat> per_gear;
  std::map<std::string, Flat, std::less<>> per_synchroniser;
};

void parse_overrides(const std::vector<std::string>& args, OverrideStore& store, std::vector<Diagnostic>& diags) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    const std::string where = "--set #" + std::to_string(i + 1) + " '" + arg + "'";
    const auto eq = arg.find('=');
    if (eq == std::string::npos || eq == 0) {
      diags.push_back({where, "", "expected key.path=value"});
      continue;
    }
    std::string path = arg.substr(0, eq);
    const std::string value = arg.substr(eq + 1);
    int gear = 0; // 0: every gear
    std::string display_prefix, synchroniser;
    if (path.rfind("synchronisers.", 0) == 0) {
      const auto dot = path.find('.', 14);
      if (dot == std::string::npos || dot == 14 || dot + 1 == path.size()) {
        diags.push_back({where, path, "expected synchronisers.NAME.section.key, e.g. synchronisers.S24.chamfer.pitch_diameter_mm"});
        continue;
      }
      synchroniser = path.substr(14, dot - 14);
      display_prefix = path.substr(0, dot + 1);
      path = path.substr(dot + 1);
      if (find_key(path) && !is_shared_key(path)) {
        diags.push_back({where, display_prefix + path, "is not shared by a synchroniser's sides; shared: " + shared_keys_text()});
        continue;
      }
    } else if (path.rfind("gears.", 0) == 0) {
      const auto dot = path.find('.', 6);
      const std::string number = path.substr(6, dot == std::string::npos ? std::string::npos : dot - 6);
      // Digits only ("+4", " 4", "04" are not gear numbers: strtol would take them), then a key.
      const bool digits = !number.empty() && number.size() <= 2 && number[0] != '0' &&
                          number.find_first_not_of("0123456789") == std::string::npos;
      const long n = digits ? std::strtol(number.c_str(), nullptr, 10) : 0;
      if (!digits || n < 1 || n > 10 || dot == std::string::npos) {
        diags.push_back({where, path, "expected gears.N.section.key with N a gear number 1..10 (digits only)"});
        continue;
      }
      if (dot + 1 == path.size()) {
        diags.push_back({where, path, "no key after gears." + number + ".; expected gears." + number + ".section.key, e.g. gears." +
                                          number + ".cone.angle_deg"});
        continue;
      }
      gear = static_cast<int>(n);
      display_prefix = path.substr(0, dot + 1);
      path = path.substr(dot + 1);
    }
    const KeySpec* spec = find_any_key(path);
    if (!spec) {
      std::string why = is_section(path) ? "is a section; give one of its keys" : "unknown key" + did_you_mean(path);
      for (auto dot = path.find('.'); dot != std::string::npos; dot = path.find('.', dot + 1))
        if (find_any_key(path.substr(0, dot))) why = path.substr(0, dot) + " is a value, not a table";
      diags.push_back({where, display_prefix + path, why});
      continue;
    }
    if (spec == &base_spec()) {
      diags.push_back({where, path, "a base file can only be named in the case file itself, not as an override"});
      continue;
    }
    if (value.size() > 4096) {
      diags.push_back({where, display_prefix + path, "value of " + std::to_string(value.size()) + " characters; at most 4096"});
      continue;
    }
    if (const auto deep = nesting_problem(value)) {
      diags.push_back({where, display_prefix + path, "value " + deep->substr(deep->find(':') + 2)});
      continue;
    }
    // The value is TOML (a number, "text", true); anything that does not parse is text,
    // except what starts like a number: that is a malformed or unrepresentable number.
    auto table = std::make_unique<toml::table>();
    try {
      toml::table parsed = toml::parse("v = " + value, std::string_view("--set"));
      if (parsed.size() == 1 && parsed.contains("v")) *table = std::move(parsed);
    } catch (const toml::parse_error& e) {
      const bool numeric = spec->kind == ValueKind::Number || spec->kind == ValueKind::Integer;
      if (numeric && !value.empty() && (std::isdigit(static_cast<unsigned char>(value[0])) || value[0] == '-' || value[0] == '+')) {
        diags.push_back({where, display_prefix + path,
                         "'" + value + "' is not a representable number (" + std::string(e.description()) + "); accepted " +
                             accepted_range(*spec)});
        continue;
      }
    }
    if (!table->contains("v")) table->insert("v", value);
    Flat& target = !synchroniser.empty() ? store.per_synchroniser[synchroniser] : gear ? store.per_gear[gear] : store.all_gears;
    target.insert_or_assign(path, Leaf{table->get("v"), where, display_prefix + path});
    store.tables.push_back(std::move(table));
  }
}

const toml::node* leaf_node(const Flat& flat, std::string_view path) {
  auto it = flat.find(path);
  return it == flat.end() ? nullptr : it->second.node;
}

// The relations between keys (cases/case_relations), once each key is valid on its own.
void cross_check(const model::Case& c, const Flat& merged, const std::string& context, std::vector<Diagnostic>& diags,
                 std::vector<Diagnostic>* warnings = nullptr) {
  // A check of several keys is reported where the user last changed one of them: at the
  // `--set` that broke it, not at a file line that is fine on its own.
  auto set_number = [](const std::string& location) {
    return location.rfind("--set #", 0) == 0 ? std::strtol(location.c_str() + 7, nullptr, 10) : 0L;
  };
  auto where = [&](std::string_view path) {
    auto it = merged.find(path);
    std::string location = it == merged.end() ? context : it->second.location;
    if (set_number(location) > 0) return location; // the key itself was set
    const std::string section(path.substr(0, path.find('.') + 1));
    long latest = 0;
    for (const auto& [other, leaf] : merged)
      if (other.rfind(section, 0) == 0 && set_number(leaf.location) > latest) {
        latest = set_number(leaf.location);
        location = leaf.location;
      }
    return location;
  };
  auto display = [&](std::string_view path) {
    auto it = merged.find(path);
    return it == merged.end() ? std::string(path) : it->second.display_path;
  };
  // The key the user changed last among those the relation reads, else the relation's own.
  auto set_of = [&](const std::string& path) {
    auto it = merged.find(path);
    return it == merged.end() ? 0L : set_number(it->second.location);
  };
  for (const Violation& v : violations_of(c)) {
    std::string key = v.key;
    if (set_of(v.key) == 0)
      for (const std::string& other : v.also)
        if (set_of(other) > set_of(key)) key = other;
    const std::string& at = key != v.key ? key : v.located_at.empty() ? v.key : v.located_at;
    diags.push_back({where(at), display(key), v.message});
  }
  if (warnings)
    for (const Violation& v : implausible_values(c)) {
      auto it = merged.find(v.key); // where the value was written: a warning blames no other key
      Diagnostic d{it == merged.end() ? context : it->second.location, display(v.key), v.message};
      const bool seen = std::any_of(warnings->begin(), warnings->end(), [&](const Diagnostic& w) {
        return w.location == d.location && w.key == d.key && w.message == d.message;
      });
      if (!seen) warnings->push_back(std::move(d));
    }
}

// Resolves one gear from the merged leaves.
model::Case resolve_gear(const Flat& merged, const std::string& context, std::vector<Diagnostic>& diags,
                         std::vector<Diagnostic>& warnings) {
  model::Case c;
  const std::size_t before = diags.size();
  std::vector<std::string_view> missing;
  for (const KeySpec& spec : case_schema()) {
    auto it = merged.find(spec.path);
    if (it != merged.end()) {
      read_leaf(spec, it->second, &c, nullptr, diags);
    } else if (spec.required) {
      missing.push_back(spec.path);
      diags.push_back({context, std::string(spec.path),
                       "missing required key (" + std::string(spec.meaning) + "; " + accepted_range(spec) + ")"});
    } else if (spec.kind == ValueKind::Number && spec.optional_number) {
      spec.optional_number(c) = model::given(spec.default_value) ? std::optional(spec.default_value * spec.scale + spec.offset) : std::nullopt;
    } else if (spec.kind == ValueKind::Number && spec.number && model::given(spec.default_value)) {
      spec.number(c) = spec.default_value * spec.scale + spec.offset;
    } else if (spec.kind == ValueKind::Integer && spec.integer && model::given(spec.default_value)) {
      spec.integer(c) = static_cast<int>(spec.default_value);
    }
  }
  if (missing.size() > 10) { // not a case at all: one cause, not a hundred lines
    diags.erase(std::remove_if(diags.begin() + static_cast<std::ptrdiff_t>(before), diags.end(),
                               [](const Diagnostic& d) { return d.message.rfind("missing required key", 0) == 0; }),
                diags.end());
    diags.push_back({context, "", std::to_string(missing.size()) + " of the required keys are missing (" +
                                      std::string(missing[0]) + ", " + std::string(missing[1]) + ", " +
                                      std::string(missing[2]) + ", ...): is this a syncopt case file? `syncopt case "
                                      "check` on cases/dct6.toml prints every key"});
  }
  if (diags.size() == before) cross_check(c, merged, context, diags, &warnings);
  return c;
}

toml::table parse_or_throw(std::string_view text, const std::string& source_name) {
  if (text.size() > kMaxCaseBytes)
    throw CaseError({{source_name, "", "case text of " + std::to_string(text.size()) + " bytes; at most 16 MiB"}});
  if (const auto deep = nesting_problem(text)) throw CaseError({{source_name, "", *deep}});
  try {
    return toml::parse(text, std::string_view(source_name));
  } catch (const toml::parse_error& e) {
    const auto& begin = e.source().begin;
    throw CaseError({{source_name + ":" + std::to_string(begin.line) + ":" + std::to_string(begin.column), "",
                      "TOML syntax error: " + std::string(e.description())}});
  }
}

std::string read_file_or_throw(const std::filesystem::path& path, const std::string& referred_from) {
  FileText file = read_case_text(path);
  if (!file.problem.empty())
    throw CaseError({{referred_from.empty() ? path.string() : referred_from, referred_from.empty() ? "" : "case.base",
                      file.problem}});
  return std::move(file.text);
}

// A file with no keys at all is one problem, not a list of every missing key.
void throw_if_empty(const toml::table& root, const std::string& file) {
  if (root.empty()) throw CaseError({{file, "", "the case file is empty (no sections or keys)"}});
}

// File problems in line order, then the `--set` ones in argument order; missing keys last.
void sort_by_location(std::vector<Diagnostic>& diags) {
  auto key = [](const Diagnostic& d) {
    long group = 1, first = 0, second = 0;
    std::string file = d.location.substr(0, d.location.find(':'));
    if (d.location.rfind("--set #", 0) == 0) {
      file.clear();
      group = 2;
      first = std::strtol(d.location.c_str() + 7, nullptr, 10);
    } else {
      const auto colon = d.location.rfind(':');
      const auto before = colon == std::string::npos ? std::string::npos : d.location.rfind(':', colon - 1);
      char* end = nullptr;
      if (before != std::string::npos) {
        first = std::strtol(d.location.c_str() + before + 1, &end, 10);
        if (end && *end == ':') {
          second = std::strtol(d.location.c_str() + colon + 1, nullptr, 10);
          group = 0;
          file = d.location.substr(0, before);
        }
      }
    }
    return std::tuple{group, file, first, second};
  };
  std::stable_sort(diags.begin(), diags.end(), [&](const Diagnostic& a, const Diagnostic& b) { return key(a) < key(b); });
}

} // namespace

// A case file parsed once, with its base: overrides are resolved against it any number of times.
struct CaseSource::Document {
  toml::table root;
  std::string file;
  toml::table base_root;
  std::string base_file;
  bool has_base = false;
  std::vector<Diagnostic> base_diagnostics; // a case.base that is no file name
};

namespace {

std::shared_ptr<const CaseSource::Document> read_document(std::string_view text, const std::string& file) {
  auto doc = std::make_shared<CaseSource::Document>();
  doc->file = file;
  doc->root = parse_or_throw(text, file);
  throw_if_empty(doc->root, file);
  // case.base: a file (often a transmission) whose top-level sections lie under this file's.
  if (const toml::node* base_name = doc->root.at_path("case.base").node()) {
    if (const auto* name = base_name->as_string()) {
      const std::filesystem::path base_path = std::filesystem::path(file).parent_path() / name->get();
      doc->base_file = base_path.string();
      doc->base_root = parse_or_throw(read_file_or_throw(base_path, location_of(file, *base_name)), doc->base_file);
      throw_if_empty(doc->base_root, doc->base_file);
      if (const toml::node* next = doc->base_root.at_path("case.base").node()) {
        const std::string names = next->as_string() ? " (it names " + next->as_string()->get() + ")" : "";
        throw CaseError({{location_of(doc->base_file, *next), "case.base",
                          "a base file cannot have a base of its own" + names + "; a base is one level deep, so no chain or cycle"}});
      }
      doc->has_base = true;
    } else {
      doc->base_diagnostics.push_back(
          {location_of(file, *base_name), "case.base", "expected a file name (a string), got " + type_name(*base_name)});
    }
  }
  return doc;
}

// A [synchronisers.NAME] table: the gears on its sides and the values they share.
struct SynchroniserTable {
  Synchroniser sides;
  Flat shared;
  std::string location; // of its `gears`
};

std::vector<SynchroniserTable> read_synchronisers(const toml::table& root, const std::string& file, std::vector<Diagnostic>& diags) {
  std::vector<SynchroniserTable> out;
  const toml::node* node = root.get("synchronisers");
  if (!node) return out;
  const toml::table* table = node->as_table();
  if (!table) {
    diags.push_back({location_of(file, *node), "synchronisers", "expected a table of [synchronisers.NAME] tables"});
    return out;
  }
  for (auto&& [key, sub] : *table) {
    const std::string display = "synchronisers." + std::string(key.str());
    const toml::table* t = sub.as_table();
    if (!t) {
      diags.push_back({location_of(file, sub), display, "expected a table"});
      continue;
    }
    SynchroniserTable s{{std::string(key.str()), {}}, {}, location_of(file, sub)};
    const toml::node* gears = t->get("gears");
    const toml::array* list = gears ? gears->as_array() : nullptr;
    if (gears) s.location = location_of(file, *gears);
    const std::string expected = "expected the gear of each side, e.g. gears = [1, 3] (one gear: a single-sided synchroniser)";
    if (!list) diags.push_back({s.location, display + ".gears", gears ? expected + ", got " + type_name(*gears) : "missing: " + expected});
    static const toml::array kNoGears;
    for (const toml::node& g : list ? *list : kNoGears) {
      const std::optional<int64_t> n = g.is_integer() ? g.value<int64_t>() : std::nullopt;
      if (!n || *n < 1 || *n > 10)
        diags.push_back({location_of(file, g), display + ".gears", "expected gear numbers 1..10, got " + shown(g)});
      else if (std::count(s.sides.gears.begin(), s.sides.gears.end(), *n))
        diags.push_back({location_of(file, g), display + ".gears", "names gear " + std::to_string(*n) + " on both sides"});
      else
        s.sides.gears.push_back(static_cast<int>(*n));
    }
    if (list && (list->empty() || list->size() > 2))
      diags.push_back({s.location, display + ".gears", "a sleeve has one or two sides: 1 or 2 gears, got " + std::to_string(list->size())});
    Flat values;
    flatten(*t, "", display + ".", file, false, values, diags, {"gears"});
    for (auto& [path, leaf] : values) {
      if (is_shared_key(path)) s.shared[path] = leaf;
      else
        diags.push_back({leaf.location, leaf.display_path,
                         "is not shared by a synchroniser's sides; set it per gear ([gears.N]) or for every gear (the top "
                         "level); shared: " + shared_keys_text()});
    }
    out.push_back(std::move(s));
  }
  return out;
}

// Every synchroniser names gears the file has, each gear in one; a gear's own table and `--set
// gears.N.` leave the values its double-sided synchroniser shares to the synchroniser.
void check_synchronisers(const std::vector<SynchroniserTable>& syncs, const std::map<int, Flat>& gear_tables,
                         const OverrideStore& overrides, std::vector<Diagnostic>& diags) {
  std::map<int, const SynchroniserTable*> owner;
  for (const SynchroniserTable& s : syncs)
    for (int g : s.sides.gears) {
      if (!gear_tables.count(g))
        diags.push_back({s.location, "synchronisers." + s.sides.name + ".gears", "the case has no gear " + std::to_string(g) + " (no [gears." +
                                                                                    std::to_string(g) + "] table)"});
      else if (owner.count(g))
        diags.push_back({s.location, "synchronisers." + s.sides.name + ".gears",
                         "gear " + std::to_string(g) + " is already a side of synchroniser " + owner[g]->sides.name});
      else
        owner[g] = &s;
    }
  auto refuse_shared = [&](int gear, const Flat& flat) {
    auto it = owner.find(gear);
    if (it == owner.end() || it->second->sides.gears.size() < 2) return;
    const Synchroniser& sides = it->second->sides;
    for (const auto& [path, leaf] : flat)
      if (is_shared_key(path))
        diags.push_back({leaf.location, leaf.display_path,
                         "is shared by both sides of synchroniser " + sides.name + " (gears " + std::to_string(sides.gears[0]) + " and " +
                             std::to_string(sides.gears[1]) + "); set it in [synchronisers." + sides.name + "] or with --set synchronisers." +
                             sides.name + "." + path});
  };
  for (const auto& [n, flat] : gear_tables) refuse_shared(n, flat);
  for (const auto& [n, flat] : overrides.per_gear) refuse_shared(n, flat);
  for (const auto& entry : overrides.per_synchroniser) { // not a structured binding: clang 14 cannot capture one
    const std::string& name = entry.first;
    const Leaf& first = entry.second.begin()->second;
    if (std::none_of(syncs.begin(), syncs.end(), [&](const SynchroniserTable& s) { return s.sides.name == name; }))
      diags.push_back({first.location, first.display_path, "the case has no synchroniser " + name});
  }
}

// The vehicle's keys (its tyre, its life) are one per transmission: the drive cycle reads them
// once, so a gear's own value (its table or --set gears.N.) would be ignored. Refused instead.
void refuse_vehicle_per_gear(const std::map<int, Flat>& gear_tables, const OverrideStore& overrides, std::vector<Diagnostic>& diags) {
  if (gear_tables.empty()) return; // a single-gear file: its gear's values are the top level's
  auto refuse = [&](const Flat& flat) {
    for (const auto& [path, leaf] : flat)
      if (is_vehicle_key(path))
        diags.push_back({leaf.location, leaf.display_path,
                         "is the vehicle's, one for the whole transmission (a drive cycle reads it once): set it at the top level "
                         "([vehicle]) or with --set " + path});
  };
  for (const auto& [n, flat] : gear_tables) refuse(flat);
  for (const auto& [n, flat] : overrides.per_gear) refuse(flat);
}

// Both sides of a sleeve on one input shaft: otherwise one gear could not be preselected while
// the other drives.
void check_halves(const std::vector<SynchroniserTable>& syncs, const CaseSet& set, std::vector<Diagnostic>& diags) {
  for (const SynchroniserTable& s : syncs) {
    if (s.sides.gears.size() != 2) continue;
    const model::Case* a = nullptr;
    const model::Case* b = nullptr;
    for (const model::Case& c : set.gears) {
      if (c.gear.number == s.sides.gears[0]) a = &c;
      if (c.gear.number == s.sides.gears[1]) b = &c;
    }
    if (!a || !b || a->transmission.gear_shaft.size() < static_cast<std::size_t>(std::max(a->gear.number, b->gear.number))) continue;
    if (a->transmission.shaft_of(a->gear.number) != a->transmission.shaft_of(b->gear.number))
      diags.push_back({s.location, "synchronisers." + s.sides.name + ".gears",
                       "gears " + std::to_string(a->gear.number) + " and " + std::to_string(b->gear.number) +
                           " are on different input shafts (transmission.gear_shaft): one could not be preselected while the other drives"});
  }
}

// One pressure valve feeds the actuators of a half: every gear on an input shaft has its supply.
void check_one_supply_per_half(const CaseSet& set, const std::map<int, Leaf>& leaves, std::vector<Diagnostic>& diags) {
  std::map<int, const model::Case*> first_on_shaft;
  for (const model::Case& c : set.gears) {
    if (c.gear.number < 1 || static_cast<std::size_t>(c.gear.number) > c.transmission.gear_shaft.size()) continue;
    const int shaft = c.transmission.shaft_of(c.gear.number);
    const auto [it, first] = first_on_shaft.emplace(shaft, &c);
    if (first || it->second->actuator.supply_pressure_pa == c.actuator.supply_pressure_pa) continue;
    // Blame the gear's own value (its table or --set gears.N.), not the shared one it differs from.
    auto own = [&](int gear) {
      const auto l = leaves.find(gear);
      return l != leaves.end() && l->second.display_path.rfind("gears.", 0) == 0;
    };
    const auto leaf = leaves.find(own(c.gear.number) || !own(it->second->gear.number) ? c.gear.number : it->second->gear.number);
    std::string others;
    for (const model::Case& o : set.gears)
      if (o.gear.number != c.gear.number && o.gear.number <= static_cast<int>(o.transmission.gear_shaft.size()) &&
          o.transmission.shaft_of(o.gear.number) == shaft)
        others += (others.empty() ? "" : ", ") + std::to_string(o.gear.number);
    std::ostringstream os;
    os << "gear " << c.gear.number << "'s supply " << c.actuator.supply_pressure_pa * 1e-5 << " bar differs from gear "
       << it->second->gear.number << "'s " << it->second->actuator.supply_pressure_pa * 1e-5 << " bar on input shaft " << shaft
       << ": one pressure valve feeds a half's actuators, so give gears " << others << " and " << c.gear.number << " the same value";
    diags.push_back({leaf == leaves.end() ? set.source : leaf->second.location,
                     leaf == leaves.end() ? "actuator.supply_pressure_bar" : leaf->second.display_path, os.str()});
  }
}

CaseSet resolve(const CaseSource::Document& doc, const std::vector<std::string>& set_overrides) {
  const toml::table& root = doc.root;
  const std::string& file = doc.file;
  std::vector<Diagnostic> diags = doc.base_diagnostics;
  Flat base;
  if (doc.has_base) {
    Flat inherited;
    flatten(doc.base_root, "", "", doc.base_file, true, inherited, diags, {"gears", "synchronisers"});
    for (auto& [path, leaf] : inherited)
      if (path.rfind("case.", 0) != 0) base[path] = leaf;
  }
  flatten(root, "", "", file, true, base, diags, {"gears", "synchronisers"});

  std::map<int, Flat> gear_tables;
  std::vector<std::unique_ptr<toml::value<int64_t>>> implied_numbers;
  const toml::table empty_table;
  if (const toml::node* gears = root.get("gears")) {
    const toml::table* table = gears->as_table();
    if (!table) diags.push_back({location_of(file, *gears), "gears", "expected a table of [gears.N] tables"});
    for (auto&& [key, node] : table ? *table : empty_table) {
      const std::string name(key.str());
      char* end = nullptr;
      const long n = std::strtol(name.c_str(), &end, 10);
      const std::string display = "gears." + name;
      if (name.empty() || *end != '\0' || n < 1 || n > 10) {
        diags.push_back({location_of(file, node), display, "expected a gear number 1..10 as the table name"});
        continue;
      }
      const toml::table* gear = node.as_table();
      if (!gear) {
        diags.push_back({location_of(file, node), display, "expected a table"});
        continue;
      }
      Flat& flat = gear_tables[static_cast<int>(n)];
      flatten(*gear, "", display + ".", file, false, flat, diags);
      if (const toml::node* given_number = leaf_node(flat, "gear.number");
          given_number && given_number->value<int64_t>() != n)
        diags.push_back({flat["gear.number"].location, display + ".gear.number",
                         "must equal the table's gear number " + name + " (or be left out)"});
      auto implied = std::make_unique<toml::value<int64_t>>(n);
      flat["gear.number"] = Leaf{implied.get(), location_of(file, node), display + ".gear.number"};
      implied_numbers.push_back(std::move(implied));
    }
  }

  OverrideStore overrides;
  parse_overrides(set_overrides, overrides, diags);
  const std::vector<SynchroniserTable> syncs = read_synchronisers(root, file, diags);
  if (!syncs.empty() && gear_tables.empty())
    diags.push_back({syncs.front().location, "synchronisers." + syncs.front().sides.name,
                     "a synchroniser's sides are gears: the file needs its [gears.N] tables"});
  check_synchronisers(syncs, gear_tables, overrides, diags);
  refuse_vehicle_per_gear(gear_tables, overrides, diags);
  auto synchroniser_of = [&](int gear) -> const SynchroniserTable* {
    for (const SynchroniserTable& s : syncs)
      if (std::count(s.sides.gears.begin(), s.sides.gears.end(), gear)) return &s;
    return nullptr;
  };
  CaseSet set;
  set.source = file;
  std::map<int, Leaf> supply_leaves; // where each gear's supply pressure was given
  for (const SynchroniserTable& s : syncs) set.synchronisers.push_back(s.sides);
  if (gear_tables.empty()) gear_tables[0] = {}; // a single-gear file: the top level is the gear
  for (auto& [n, flat] : gear_tables) {
    Flat merged = base;
    const SynchroniserTable* sync = synchroniser_of(n);
    if (sync)
      for (auto& [path, leaf] : sync->shared) merged[path] = leaf;
    for (auto& [path, leaf] : flat) merged[path] = leaf;
    for (auto& [path, leaf] : overrides.all_gears) merged[path] = leaf;
    if (sync)
      if (auto it = overrides.per_synchroniser.find(sync->sides.name); it != overrides.per_synchroniser.end())
        for (auto& [path, leaf] : it->second) merged[path] = leaf;
    const int number = n ? n : [&] {
      const toml::node* node = leaf_node(merged, "gear.number");
      return node ? static_cast<int>(node->value<int64_t>().value_or(0)) : 0;
    }();
    if (auto it = overrides.per_gear.find(number); it != overrides.per_gear.end())
      for (auto& [path, leaf] : it->second) merged[path] = leaf;
    const std::string context = n ? file + ": gear " + std::to_string(n) : file;
    set.gears.push_back(resolve_gear(merged, context, diags, set.warnings));
    if (auto it = merged.find("actuator.supply_pressure_bar"); it != merged.end()) supply_leaves[set.gears.back().gear.number] = it->second;
  }
  if (const toml::node* name = leaf_node(base, "case.name"); name && name->as_string()) set.name = name->as_string()->get();
  if (overrides.all_gears.count("case.name")) set.name = overrides.all_gears["case.name"].node->value_or(set.name);
  set.default_gear = set.gears.empty() ? 0 : set.gears.front().gear.number;
  Flat file_level = base;
  for (auto& [path, leaf] : overrides.all_gears) file_level[path] = leaf;
  if (auto it = file_level.find(default_gear_spec().path); it != file_level.end()) {
    double value = 0;
    if (read_leaf(default_gear_spec(), it->second, nullptr, &value, diags)) {
      set.default_gear = static_cast<int>(value);
      const bool known = std::any_of(set.gears.begin(), set.gears.end(),
                                     [&](const model::Case& c) { return c.gear.number == set.default_gear; });
      if (!known) diags.push_back({it->second.location, it->second.display_path, "the case has no such gear"});
    }
  }
  for (model::Case& c : set.gears) c.name = set.name;
  for (const auto& [n, flat] : overrides.per_gear) {
    const int gear = n; // a structured binding cannot be captured before C++20's P1091 (clang 14)
    const bool known = std::any_of(set.gears.begin(), set.gears.end(), [&](const model::Case& c) { return c.gear.number == gear; });
    if (!known)
      diags.push_back({flat.begin()->second.location, flat.begin()->second.display_path,
                       "the case has no gear " + std::to_string(n)});
  }
  check_halves(syncs, set, diags);
  if (diags.empty()) check_one_supply_per_half(set, supply_leaves, diags);
  if (!diags.empty()) {
    sort_by_location(diags);
    throw CaseError(std::move(diags));
  }
  return set;
}

} // namespace

const std::vector<std::string_view>& synchroniser_shared_keys() {
  // The sleeve and what moves with it serve both sides: its spline (pitch diameter and teeth), its
  // mass with fork, rod and piston, the detent, the actuator's piston (model.md section 15).
  static const std::vector<std::string_view> keys = {"chamfer.pitch_diameter_mm", "chamfer.teeth",    "sleeve.mass_kg",
                                                     "detent.force_n",            "detent.travel_mm", "actuator.piston_diameter_mm"};
  return keys;
}

const Synchroniser* CaseSet::synchroniser_of(int gear) const {
  for (const Synchroniser& s : synchronisers)
    if (std::count(s.gears.begin(), s.gears.end(), gear)) return &s;
  return nullptr;
}

KeyAddress CaseSet::address_of(int number) const {
  KeyAddress a{number, gears.size() > 1, "", 0};
  if (const Synchroniser* s = synchroniser_of(number); s && s->gears.size() == 2) {
    a.synchroniser = s->name;
    a.other_side = s->gears[0] == number ? s->gears[1] : s->gears[0];
  }
  return a;
}

std::vector<std::string> CaseSet::override_prefixes(int number, std::string_view key) const {
  const KeyAddress at = address_of(number);
  if (key != "actuator.supply_pressure_bar" || !at.several_gears) return {at.prefix(key)};
  std::vector<std::string> out;
  const model::Case& c = gear(number);
  for (const model::Case& o : gears)
    if (o.gear.number <= static_cast<int>(c.transmission.gear_shaft.size()) && number <= static_cast<int>(c.transmission.gear_shaft.size()) &&
        c.transmission.shaft_of(o.gear.number) == c.transmission.shaft_of(number))
      out.push_back("gears." + std::to_string(o.gear.number) + ".");
  return out;
}

bool KeyAddress::shared(std::string_view key) const {
  const auto& keys = synchroniser_shared_keys();
  return !synchroniser.empty() && std::find(keys.begin(), keys.end(), key) != keys.end();
}

std::string KeyAddress::prefix(std::string_view key) const {
  if (shared(key)) return "synchronisers." + synchroniser + ".";
  if (is_vehicle_key(key)) return "";
  return several_gears ? "gears." + std::to_string(gear) + "." : "";
}

std::string KeyAddress::table(std::string_view key) const {
  if (shared(key)) return "[synchronisers." + synchroniser + "]";
  if (is_vehicle_key(key)) return "";
  return several_gears ? "[gears." + std::to_string(gear) + "]" : "";
}

CaseError::CaseError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(join_diagnostics(diagnostics)), diagnostics_(std::move(diagnostics)) {}

const model::Case& CaseSet::gear(int number) const {
  std::string known;
  for (const model::Case& c : gears) {
    if (c.gear.number == number) return c;
    known += (known.empty() ? "" : ", ") + std::to_string(c.gear.number);
  }
  throw CaseError({{source, "gear", "the case has no gear " + std::to_string(number) + "; it has " + known}});
}

CaseSource CaseSource::from_text(std::string_view text, const std::string& source_name) {
  CaseSource source;
  source.document_ = read_document(text, source_name);
  return source;
}

CaseSource CaseSource::from_file(const std::filesystem::path& path) {
  return from_text(read_file_or_throw(path, ""), path.string());
}

CaseSet CaseSource::resolve(const std::vector<std::string>& set_overrides) const {
  return syncopt::cases::resolve(*document_, set_overrides);
}

CaseSet load_case_text(std::string_view text, const std::string& source_name, const std::vector<std::string>& set_overrides) {
  return CaseSource::from_text(text, source_name).resolve(set_overrides);
}

CaseSet load_case_file(const std::filesystem::path& path, const std::vector<std::string>& set_overrides) {
  return CaseSource::from_file(path).resolve(set_overrides);
}

std::vector<Diagnostic> relation_problems(const model::Case& c, const std::string& context) {
  std::vector<Diagnostic> diags;
  cross_check(c, Flat{}, context, diags);
  return diags;
}

void validate(const model::Case& c, const std::string& context) {
  std::vector<Diagnostic> diags;
  model::Case copy = c; // the schema's accessors take a mutable case
  // SI -> file units and back may move a value on its range's end by an ulp: not a violation.
  auto accepted = [](const KeySpec& spec, double v) { return spec.accepts(v) || spec.accepts(v * (1 - 1e-12)) || spec.accepts(v * (1 + 1e-12)); };
  auto refuse = [&](const KeySpec& spec, double v, const std::string& which) {
    std::ostringstream os;
    os << which << "value " << v << (spec.unit.empty() ? "" : " " + std::string(spec.unit)) << " is outside the accepted range "
       << accepted_range(spec) << " (" << spec.meaning << ")";
    diags.push_back({context, std::string(spec.path), os.str()});
  };
  for (const KeySpec& spec : case_schema()) {
    if (spec.kind == ValueKind::Number) {
      if (const auto si = spec.si(copy); si && !accepted(spec, (*si - spec.offset) / spec.scale)) refuse(spec, (*si - spec.offset) / spec.scale, "");
    } else if (spec.kind == ValueKind::Integer && spec.integer) {
      if (!spec.accepts(spec.integer(copy))) refuse(spec, spec.integer(copy), "");
    } else if (spec.kind == ValueKind::NumberList && spec.numbers) {
      const std::vector<double>& values = spec.numbers(copy);
      for (std::size_t i = 0; i < values.size(); ++i)
        if (!accepted(spec, (values[i] - spec.offset) / spec.scale))
          refuse(spec, (values[i] - spec.offset) / spec.scale, "element " + std::to_string(i + 1) + " ");
    }
  }
  if (diags.empty())
    for (const Violation& v : violations_of(c)) diags.push_back({context, v.key, v.message});
  if (!diags.empty()) throw CaseError(std::move(diags));
}

std::filesystem::path bundled_cases_dir() {
  if (const char* dir = std::getenv("SYNCOPT_CASES_DIR"); dir && *dir) return dir;
  // Installed: <prefix>/bin/syncopt (or python3 with the module) and <prefix>/share/syncopt/cases.
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path installed = exe.parent_path().parent_path() / "share" / "syncopt" / "cases";
    if (std::filesystem::is_regular_file(installed / "paper_4th_gear.toml", ec)) return installed;
  }
  return SYNCOPT_CASES_DIR; // the source tree of this build
}

std::filesystem::path default_case_path() { return bundled_cases_dir() / "paper_4th_gear.toml"; }

} // namespace syncopt::cases
