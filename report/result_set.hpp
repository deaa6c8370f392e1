#pragma once
// A command's result set: the files of one run, written into a directory whole or not at all
// (the CLI's --out DIR, Python's out_dir), so the directory holds the previous set or this one.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace syncopt::report {

/// A result directory that cannot be written: exit 2, with nothing written.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Checks before any computation that `--out DIR` (`option`, as the front end names it) can take a result set: DIR is new, empty or
/// a result set syncopt wrote (it holds the marker file), and its parent lets us create a
/// directory beside it. Throws OutputError naming the problem.
void check_output_dir(const std::filesystem::path& dir, const std::string& option = "--out");

/// Files of one run: staged in memory, written by commit() into a sibling temporary directory
/// that then replaces DIR whole (an atomic exchange), so DIR holds either the previous result
/// set or this one, never a mix and never half a file, also when the run is interrupted.
class OutputFiles {
 public:
  /// `option`: how the front end names the directory in messages ("--out", "out_dir").
  explicit OutputFiles(std::filesystem::path dir, std::string option = "--out") : dir_(std::move(dir)), option_(std::move(option)) {}
  void add(const std::string& name, std::string content);
  /// Writes and swaps in the set; returns the paths written. OutputError if it cannot.
  std::vector<std::filesystem::path> commit() const;
  const std::filesystem::path& dir() const { return dir_; }

  static constexpr const char* kMarker = ".syncopt-result"; ///< marks a directory as a result set

 private:
  std::filesystem::path dir_;
  std::string option_;
  std::vector<std::pair<std::string, std::string>> files_;
};

} // namespace syncopt::report
