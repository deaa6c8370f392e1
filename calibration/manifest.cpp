#include "syncopt/calibration/manifest.hpp"

#include <cmath>
#include <set>

#include <toml++/toml.h>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/cases/input_guard.hpp"
#include "syncopt/common/enum_names.hpp"
#include "syncopt/common/text.hpp"

namespace syncopt::calibration {
namespace {

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  std::string at(const toml::node& n) const {
    const auto& b = n.source().begin;
    return source_ + ":" + std::to_string(b.line) + ":" + std::to_string(b.column);
  }
  [[noreturn]] void refuse(const toml::node& n, const std::string& key, const std::string& message) const {
    throw cases::CaseError({{at(n), key, message}});
  }

  double number(const toml::node& n, const std::string& key, double min, double max, bool min_open = false) const {
    const std::optional<double> v = n.value<double>();
    const std::string range = std::string(min_open ? "(" : "[") + common::shortest_number(min) + ", " + common::shortest_number(max) + "]";
    if (!v) refuse(n, key, "expected a number in " + range);
    if (!std::isfinite(*v) || *v > max || (min_open ? *v <= min : *v < min))
      refuse(n, key, common::shortest_number(*v) + " is outside the accepted range " + range);
    return *v;
  }

  std::map<Channel, double> per_channel(const toml::node& n, const std::string& key, double min, double max) const {
    const toml::table* t = n.as_table();
    if (t == nullptr) refuse(n, key, "expected a table of channel = value, channels " + common::quoted_list(common::names_of<Channel>()));
    std::map<Channel, double> out;
    for (const auto& [name, value] : *t) {
      const auto ch = common::parse_choice<Channel>(name.str());
      if (!ch) refuse(value, key + "." + std::string(name.str()), "not a channel; accepted: " + common::quoted_list(common::names_of<Channel>()));
      out[*ch] = number(value, key + "." + std::string(name.str()), min, max, true);
    }
    return out;
  }

  TraceEntry entry(const toml::table& t, const std::filesystem::path& dir, std::size_t index) const {
    TraceEntry e;
    e.location = at(t);
    const std::string key = "trace[" + std::to_string(index) + "]";
    static const std::set<std::string> known = {"file", "gear", "set", "time_offset_ms", "fit_time_offset", "end_ms",
                                                "weights", "noise", "tolerance", "phase_tolerance_ms"};
    for (const auto& [name, value] : t)
      if (!known.count(std::string(name.str())))
        refuse(value, key + "." + std::string(name.str()),
               "unknown key; accepted: " + common::quoted_list(std::vector<std::string>(known.begin(), known.end())));
    const toml::node* file = t.get("file");
    if (file == nullptr || !file->is_string()) refuse(t, key + ".file", "each [[trace]] needs file = \"path of its CSV\"");
    e.file = dir / file->value<std::string>().value();
    if (const toml::node* g = t.get("gear")) {
      const std::optional<int64_t> v = g->value_exact<int64_t>();
      if (!v || *v < 1 || *v > 16) refuse(*g, key + ".gear", "expected a gear number in [1, 16]");
      e.gear = static_cast<int>(*v);
    }
    if (const toml::node* s = t.get("set")) {
      const toml::array* a = s->as_array();
      if (a == nullptr) refuse(*s, key + ".set", "expected a list of \"key=value\" case overrides");
      for (const toml::node& item : *a) {
        if (!item.is_string()) refuse(item, key + ".set", "expected \"key=value\" (a string), a case override");
        e.overrides.push_back(item.value<std::string>().value());
      }
    }
    if (const toml::node* o = t.get("time_offset_ms")) e.time_offset_s = number(*o, key + ".time_offset_ms", -1e7, 1e7) * 1e-3; // any rig clock: about 2.8 h either way
    if (const toml::node* f = t.get("fit_time_offset")) {
      if (!f->is_boolean()) refuse(*f, key + ".fit_time_offset", "expected true or false");
      e.fit_time_offset = f->value<bool>().value();
    }
    if (const toml::node* end = t.get("end_ms")) e.end_s = number(*end, key + ".end_ms", 0, 1e5, true) * 1e-3;
    if (const toml::node* w = t.get("weights")) e.weights = per_channel(*w, key + ".weights", 0, 1e6);
    // A noise far below any transducer's (1e-12 of the channel's SI unit: a picometre, a
    // picopascal) would overflow the weighted cost: refused, not fitted to "converged after 0".
    if (const toml::node* n = t.get("noise")) e.noise_sd = per_channel(*n, key + ".noise", 1e-12, 1e9);
    if (const toml::node* tol = t.get("tolerance")) e.rms_tolerance = per_channel(*tol, key + ".tolerance", 0, 1e9);
    if (const toml::node* p = t.get("phase_tolerance_ms")) e.phase_tolerance_s = number(*p, key + ".phase_tolerance_ms", 0, 1e5, true) * 1e-3;
    return e;
  }

 private:
  std::string source_;
};

} // namespace

Manifest read_manifest(const std::filesystem::path& path) {
  const cases::FileText file = cases::read_case_text(path);
  if (!file.problem.empty()) throw cases::CaseError({{path.string(), "file", file.problem}});
  if (const auto deep = cases::nesting_problem(file.text)) throw cases::CaseError({{path.string(), "", *deep}});
  toml::table root;
  try {
    root = toml::parse(file.text, std::string_view(path.string()));
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw cases::CaseError({{path.string() + ":" + std::to_string(b.line) + ":" + std::to_string(b.column), "",
                             "TOML syntax error: " + std::string(e.description())}});
  }
  const Reader reader(path.string());
  Manifest m;
  m.source = path.string();
  for (const auto& [name, value] : root)
    if (name.str() != "trace") reader.refuse(value, std::string(name.str()), "unknown key; a manifest holds [[trace]] tables");
  const toml::array* traces = root["trace"].as_array();
  if (traces == nullptr || traces->empty())
    throw cases::CaseError({{path.string(), "trace", "the manifest lists no [[trace]] tables (each: file = \"...\", its operating point)"}});
  if (traces->size() > kMaxTraces)
    reader.refuse(*traces, "trace", "the manifest lists " + std::to_string(traces->size()) + " traces; accepted at most " +
                                        std::to_string(kMaxTraces) + " (a fit of more shifts: fit them in groups, or resample)");
  const std::filesystem::path dir = path.parent_path();
  for (std::size_t i = 0; i < traces->size(); ++i) {
    const toml::table* t = (*traces)[i].as_table();
    if (t == nullptr) reader.refuse((*traces)[i], "trace", "expected [[trace]] tables");
    m.traces.push_back(reader.entry(*t, dir, i + 1));
  }
  return m;
}

} // namespace syncopt::calibration
