#pragma once
// Writes `--set` changes into a case file's own text, keeping its comments, order and layout:
// a key the file sets has its value replaced on its line (the comment after it kept in its
// column where it fits); a key it inherits gets a line of its own at the end of the table that
// should hold it, with a note saying where the old value came from. The caller checks that the
// text loads to the case it meant (commands/case_apply).

#include <string>
#include <string_view>
#include <vector>

namespace syncopt::cases {

/// One change: `table` is where the value goes ("" the top level, "gears.4", "synchronisers.S24"),
/// `key` the schema's key under it ("cone.angle_deg"), `value` its TOML text ("6.96", "\"both\"").
struct KeyChange {
  std::string table;
  std::string key;
  std::string value;
  std::string note; ///< the comment of a line that has to be added (the key was inherited)
};

/// A run of lines that differ, as a unified diff numbers them (1-based; a count of 0 is an
/// insertion after `old_line`).
struct EditHunk {
  int old_line = 0;
  int old_count = 0;
  int new_line = 0;
  int new_count = 0;
  std::vector<std::string> removed;
  std::vector<std::string> added;
};

struct EditedText {
  std::string text;
  std::vector<EditHunk> hunks; ///< in file order
};

/// Applies the changes to `text` (a case file named `source_name` in messages). Each change
/// replaces the value where the table sets the key and, for the top level, also where a gear's or a
/// synchroniser's table sets it (an override for every gear beats them, so the file must say the
/// same); otherwise adds the key to the table. Throws common::InputError ("case") where the text is
/// not TOML or the file defines the table without a header of its own to add the line under.
EditedText edit_case_text(std::string_view text, const std::string& source_name, const std::vector<KeyChange>& changes);

/// The hunks as a unified diff (`diff -U0`) from `from_name` to `to_name`.
std::string unified_diff(const EditedText& edited, const std::string& from_name, const std::string& to_name);

} // namespace syncopt::cases
