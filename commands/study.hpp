#pragma once
// `study`: Monte Carlo, Latin hypercube or full factorial over uncertain case values of one gear,
// one engagement per sample, the rows streamed to a file (study/), then summarised: what fraction
// of shifts fails, how, and what drives it. Planning and running are apart because under MPI
// every rank plans (and checks) the same study before MPI starts, and only rank 0 writes.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/commands/run_control.hpp"
#include "syncopt/study/runner.hpp"
#include "syncopt/study/sampling.hpp"

namespace syncopt::commands {

struct StudyOptions {
  std::optional<int> gear;                  ///< nothing: the case's default gear
  std::vector<study::UncertainKey> vary;    ///< at least one (study::parse_uncertain_key reads them)
  std::uint64_t samples = 1000;             ///< 1 to study::kMaxSamples (a full factorial: the product of the levels)
  std::uint64_t seed = 1;
  study::Sampling sampling = study::Sampling::MonteCarlo;
  std::optional<double> alignment_rad;      ///< fixed psi_0, in cases::kAlignment; nothing: uniform over one pitch
  bool margins = false;                     ///< each sample's design-only constraint margins too

  std::optional<OptionsError> problem() const;
  bool IsValid(std::string* why) const;
};

/// A study as planned: its sampler and fingerprint (what --resume and every MPI rank compare).
struct PlannedStudy {
  study::Sampler sampler;
  std::string fingerprint;
};

/// Throws OptionsError, cases::CaseError (a gear the case lacks), std::invalid_argument from the
/// sampler for a key it cannot vary. `identity`: the lines naming the build and the case
/// (version, case SHA-256) that the fingerprint carries beside the plan.
PlannedStudy plan_study(const cases::CaseSet& set, const StudyOptions& options,
                        const std::vector<std::pair<std::string, std::string>>& identity);

struct StudyResult {
  std::uint64_t ran = 0;          ///< samples run by this call (a resumed study's earlier rows not counted)
  study::StudySummary summary;    ///< of every row in the file
  double run_s = 0;               ///< wall time of the samples run now
};

/// Runs `planned` into `csv` (resume: continues the study the file holds, after comparing its
/// fingerprint), then summarises the file. run.progress's first call gives the rows the file held
/// before this run (0 for a new study), later calls the rows in the file; run.cancel stops between
/// blocks with the rows so far kept (parallel::Cancelled). `remote`: other MPI ranks' workers.
StudyResult run_study(const PlannedStudy& planned, const std::filesystem::path& csv, bool resume, const RunControl& run = {},
                      study::RemoteWorkers* remote = nullptr);

} // namespace syncopt::commands
