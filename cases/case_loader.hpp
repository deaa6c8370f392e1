#pragma once
// Reads a case file (TOML) into plain SI structs, validating every key. A file holds one
// gear's synchroniser (top-level sections), or a transmission: top-level sections shared by
// all gears plus one `[gears.N]` table per gear that overrides them (see README "Case files").
// `--set key.path=value` overrides apply to every gear after the merge; `gears.N.key.path`
// overrides one gear.

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "syncopt/model/parameters.hpp"

namespace syncopt::cases {

/// One problem found in a case: where (`file:line:column`, or `--set #N`), which key, what.
struct Diagnostic {
  std::string location;
  std::string key;
  std::string message;
  std::string str() const; ///< "location: key: message"
};

/// Invalid input: every problem of the file at once. The CLI maps this to exit code 2.
class CaseError : public std::runtime_error {
 public:
  explicit CaseError(std::vector<Diagnostic> diagnostics);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

/// A sleeve and the gears it engages, one per side (one gear: single-sided), both on one input
/// shaft: a `[synchronisers.NAME]` table. Its sides' cases hold the same value of every key of
/// synchroniser_shared_keys() (model.md section 15).
struct Synchroniser {
  std::string name;
  std::vector<int> gears;
};

/// The keys both sides of a synchroniser share: the sleeve's spline, mass, detent and piston.
const std::vector<std::string_view>& synchroniser_shared_keys();

/// How a gear's keys are written back to its case (a fix's --set line and TOML patch): bare in a
/// single-gear file, under `gears.N.` in a file of several, under `synchronisers.NAME.` for a key
/// both sides of the gear's double-sided synchroniser share.
struct KeyAddress {
  int gear = 0;
  bool several_gears = false;
  std::string synchroniser; ///< the gear's double-sided synchroniser; empty: none
  int other_side = 0;       ///< its other gear
  bool shared(std::string_view key) const;
  std::string prefix(std::string_view key) const; ///< "", "gears.4." or "synchronisers.S24."
  std::string table(std::string_view key) const;  ///< "", "[gears.4]" or "[synchronisers.S24]"
};

/// The resolved content of one case file: one validated Case per gear, ordered by gear.
struct CaseSet {
  std::string source;
  std::string name;
  int default_gear = 0;
  std::vector<model::Case> gears;
  /// The file's [synchronisers.NAME] tables, in file order (none: each gear its own).
  std::vector<Synchroniser> synchronisers;
  /// Values accepted but implausible (cases::implausible_values), each once for all gears.
  std::vector<Diagnostic> warnings;

  /// The case of gear `number`; throws CaseError naming the gears the file has.
  const model::Case& gear(int number) const;
  /// The synchroniser with gear `number` on a side, or nullptr.
  const Synchroniser* synchroniser_of(int number) const;
  KeyAddress address_of(int number) const;
  /// The `--set` prefixes that give gear `number` a new value of `key` the loader accepts: its
  /// synchroniser's for a key both sides share, every gear of its half for the supply pressure
  /// (one valve per half), else its own ("gears.N.", or "" in a single-gear file).
  std::vector<std::string> override_prefixes(int number, std::string_view key) const;
};

/// A case file read and parsed once (with its base), to resolve with different overrides: a
/// study varying one value validates each exactly as `--set`, without reading the files again.
/// resolve() may be called from several threads at once.
class CaseSource {
 public:
  static CaseSource from_file(const std::filesystem::path& path);
  static CaseSource from_text(std::string_view text, const std::string& source_name);
  CaseSet resolve(const std::vector<std::string>& set_overrides = {}) const;
  struct Document;

 private:
  std::shared_ptr<const Document> document_;
};

CaseSet load_case_file(const std::filesystem::path& path, const std::vector<std::string>& set_overrides = {});
CaseSet load_case_text(std::string_view text, const std::string& source_name,
                       const std::vector<std::string>& set_overrides = {});

/// The checks across keys the loader makes once every key is in its range (static friction
/// above dynamic, ...), for a case built in code: what a study's sampled values break.
std::vector<Diagnostic> relation_problems(const model::Case& c, const std::string& context);

/// A Case built in code checked as a file would be: every key the schema knows within its range,
/// then every relation (cases/case_relations); throws CaseError naming each problem at `context`.
void validate(const model::Case& c, const std::string& context);

/// Where the bundled cases are: $SYNCOPT_CASES_DIR when set; else, installed, share/syncopt/cases
/// beside the running program's bin/ folder; else the source tree syncopt was built from.
std::filesystem::path bundled_cases_dir();

/// The bundled default case, `paper_4th_gear.toml` in bundled_cases_dir().
std::filesystem::path default_case_path();

} // namespace syncopt::cases
