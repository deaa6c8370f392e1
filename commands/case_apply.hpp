#pragma once
// `case apply`: writes `--set` changes into a case file, keeping its comments, order and layout
// (cases/case_edit), and proves the written file loads to exactly the case the changes give the
// original (the loader's own answer), or writes nothing.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "syncopt/cases/case_edit.hpp"
#include "syncopt/commands/answer_sets.hpp"
#include "syncopt/commands/run_control.hpp"

namespace syncopt::commands {

struct CaseApplyOptions {
  std::filesystem::path file;                ///< the case file to change
  std::vector<std::string> sets;             ///< `key.path=value`, as `--set` takes them (after --from's)
  std::optional<std::filesystem::path> from; ///< a result's JSON whose answer to write (commands/answer_sets)
  AnswerPick pick;                           ///< which of its answers
  std::optional<std::filesystem::path> out;  ///< write the changed file here (a new file)
  bool in_place = false;                     ///< write it over `file`
  std::string date;                          ///< of the notes on added lines, YYYY-MM-DD (empty: today, UTC)

  std::optional<OptionsError> problem() const;
  bool IsValid(std::string* why) const;
};

/// One `--set` as written into the file.
struct AppliedChange {
  std::string set;    ///< the `--set` text
  std::string table;  ///< "" (top level), "gears.4", "synchronisers.S24"
  std::string key;    ///< the schema's key
  std::string value;  ///< as written (TOML)
  std::string was;    ///< the value it replaces, in file units, as the loader resolved it
  std::string origin; ///< where that came from, for an inherited key ("[cone]", "base dct6.toml", "the default")
};

struct CaseApplyResult {
  std::string source;                 ///< the file changed
  std::optional<std::string> written; ///< the file written; none: a preview
  std::vector<AppliedChange> changes;
  cases::EditedText edited;
  std::string diff;                   ///< unified, from the file to what was (or would be) written
};

/// Throws cases::CaseError for a file or change the loader refuses, OptionsError for the options
/// (a missing file, an existing --out, --out with --in-place, a --from that is no result or holds no answer), common::InputError where the file's
/// layout has no table to add a key to; nothing is written then.
CaseApplyResult case_apply(const CaseApplyOptions& options);

} // namespace syncopt::commands
