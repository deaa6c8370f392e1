#pragma once
// Where a result came from, written into every JSON and report: the syncopt version and commit,
// the command line, the date and a hash of the resolved case (every value that was used, so two
// results with the same hash come from the same inputs whatever the files looked like).

#include <string>

#include <nlohmann/json.hpp>

#include "syncopt/cases/case_loader.hpp"

namespace syncopt::report {

struct Provenance {
  std::string version;      ///< "0.1.0"
  std::string git_commit;   ///< of the build, "unknown" outside a git checkout
  std::string command_line; ///< the arguments as given, each quoted where a shell would need it
  std::string date_utc;     ///< ISO 8601, seconds
  std::string case_sha256;  ///< of the resolved case set, its source path left out
};

/// Called once by main() with its arguments.
void record_command_line(int argc, const char* const* argv);

Provenance provenance_of(const cases::CaseSet& set);
/// The same over the cases a study ran (a sweep's one case per value).
Provenance provenance_of(const std::vector<model::Case>& cases);
nlohmann::json provenance_json(const Provenance& p);

/// `json` with a "provenance" object for the cases it came from (and the set's "warnings", if any).
nlohmann::json with_provenance(nlohmann::json json, const cases::CaseSet& set);
nlohmann::json with_provenance(nlohmann::json json, const std::vector<model::Case>& cases);

/// SHA-256 of `bytes`, as 64 lowercase hex digits (FIPS 180-4).
std::string sha256_hex(const std::string& bytes);

} // namespace syncopt::report
