#pragma once
// Conventions every subcommand follows (docs/commands.md "Conventions"): options, exit codes, output.

#include <exception>
#include <filesystem>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/commands/run_control.hpp"
#include "syncopt/optim/solve.hpp"
#include "syncopt/report/result_set.hpp"
#include "syncopt/report/provenance.hpp"
#include "syncopt/report/results_json.hpp"

namespace syncopt::apps {

// A command's result set (report/result_set): --out DIR, written whole or not at all.
using report::OutputError;
using report::OutputFiles;
using report::check_output_dir;

// The JSON writers every subcommand uses (report/provenance.hpp, report/results_json.hpp).
using report::design_json;
using report::number_or_null;
using report::with_provenance;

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
  int threads = 1;               ///< workers for a batch's independent items (the CLI's default: all cores)
  bool verbose = false;          ///< list every result file written (else one line says how many, where)
  bool quiet = false;            ///< no progress and no "wrote" line on stderr (warnings and errors still)
};

/// Loads the case named by the options (or the default), applying the overrides.
cases::CaseSet load_cases(const CommonOptions& options);


/// --algorithm's choices: every back end's algorithms (optim/backends.cpp).
std::vector<std::string> algorithm_choices();

/// The case file named by the options (or the default), read once, to resolve many times.
cases::CaseSource case_source(const CommonOptions& options);

/// The gears a `--gear all|N` option names (CaseError for a gear the case lacks).
std::vector<const model::Case*> selected_gears(const cases::CaseSet& set, const std::string& choice);

/// The exit code of a run that ended with `error`, told on `err` in the command line's words: the
/// case's problems, a result directory, an input error (its option named by flag) and the
/// machine's memory limit are exit 2; anything else, a std::invalid_argument that is not an input
/// error included, is a bug: exit 3 with "internal error".
int failure_exit(std::exception_ptr error, std::ostream& err);

/// The flag that sets an options struct's field ("oil_temps_c" -> "--oil-temp"): the command
/// line's words for a commands::OptionsError; a field no flag sets is named as it is.
std::string flag_of(const std::string& field);

/// A text table's design columns: the headings ("  alpha [deg]  D_C [mm] ...") and one row's
/// cells, each right-aligned under its heading with the table's decimals.
std::string design_headings();
std::string design_cells(const std::vector<double>& x);

/// After a commit: one line on stderr, "wrote N files to DIR", and with --verbose each path.
void say_written(const std::vector<std::filesystem::path>& written, const CommonOptions& options);


} // namespace syncopt::apps
