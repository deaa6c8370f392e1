#pragma once
// Conventions every subcommand follows (README "Conventions"): options, exit codes, output.

#include <filesystem>
#include <string>
#include <vector>

#include "cases/case_loader.hpp"

namespace syncopt::apps {

/// Exit codes: the contract with scripts. Outside CLI11's 100-127.
enum ExitCode : int {
  kSuccess = 0,       ///< done, and the result is feasible / engaged
  kResultFailed = 1,  ///< a valid run whose result is infeasible or failed
  kBadInput = 2,      ///< bad input or usage
  kInternalError = 3, ///< a bug in syncopt
};

/// Options shared by every subcommand.
struct CommonOptions {
  std::string case_path;         ///< empty: the bundled default case
  std::vector<std::string> sets; ///< `--set key.path=value`, in order
  bool json = false;             ///< one JSON object on stdout
  std::string out_dir;           ///< empty: write no files
};

/// Loads the case named by the options (or the default), applying the overrides.
cases::CaseSet load_cases(const CommonOptions& options);

/// The gears a `--gear all|N` option names (CaseError for a gear the case lacks).
std::vector<const model::Case*> selected_gears(const cases::CaseSet& set, const std::string& choice);

/// Files of one run: staged in memory, written to DIR only by commit(), each through a
/// temporary name and a rename, so a failed run leaves nothing half-written.
class OutputFiles {
 public:
  explicit OutputFiles(std::filesystem::path dir) : dir_(std::move(dir)) {}
  void add(const std::string& name, std::string content);
  /// Creates DIR if needed and moves every staged file into place; returns the paths written.
  std::vector<std::filesystem::path> commit() const;
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  std::vector<std::pair<std::string, std::string>> files_;
};

} // namespace syncopt::apps
