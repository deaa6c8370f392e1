#pragma once
// Running a study: every sample one engagement, on a pool of threads, the rows streamed to a CSV
// file in sample order as blocks complete (memory bounded at any sample count); a study whose
// file is cut short resumes from it. The summary is computed from the file alone, so a resumed
// study and an uninterrupted one summarise identically.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "syncopt/model/engagement.hpp"
#include "syncopt/parallel/cancellation.hpp"
#include "syncopt/study/sampling.hpp"
#include "syncopt/study/statistics.hpp"

namespace syncopt::study {

/// The outcome of a sample whose values break a relation between keys (static friction below
/// dynamic, ...): not a shift, counted on its own.
inline constexpr const char* kRejectedOutcome = "rejected_sample";

/// The study file could not be read or written (a full disk, a permission): the machine's
/// problem, not the input's and not a bug.
class StudyFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct StudyOptions {
  int threads = 1;
  std::uint64_t block_samples = 64; ///< samples a worker takes at a time
  bool resume = false;              ///< continue the file's study (else the file must not exist)
  /// Everything that defines the study, one "name: value" line each (study_fingerprint): written
  /// beside the rows before the first one, and compared first on --resume.
  std::string fingerprint;
  /// Checked before each block: once set, the workers stop, the rows written so far stay and
  /// run_study throws parallel::Cancelled.
  const parallel::CancelToken* cancel = nullptr;
};

/// The fingerprint of a study: its plan (keys and distributions, sampling, seed, samples,
/// alignment, margins) and `identity` lines the caller adds (version, resolved case hash, ...).
std::string study_fingerprint(const Sampler& sampler, const std::vector<std::pair<std::string, std::string>>& identity);

/// The fingerprint file of a study file: DIR/study.fingerprint beside DIR/study.csv.
std::filesystem::path fingerprint_path(const std::filesystem::path& csv);

/// The first line where two fingerprints differ, as "gear 4 in A, 3 in B"; empty when they agree.
std::string fingerprint_difference(const std::string& a, const std::string& b, const std::string& a_name, const std::string& b_name);

struct Progress {
  std::uint64_t done = 0, total = 0; ///< samples in the file
  std::uint64_t first = 0;           ///< samples the file held before this run (a resumed study)
  double samples_per_s = 0;          ///< of this run
  double seconds_left = 0;
};

std::string csv_header(const Sampler& sampler);

/// One sample as its CSV row (with its line end): its values, outcome and measures.
std::string evaluate_row(const Sampler& sampler, std::uint64_t index);

/// The rows of samples [from, to), in order, computed on `threads`.
std::string block_rows(const Sampler& sampler, std::uint64_t from, std::uint64_t to, int threads = 1);

/// The other processes of a distributed study as the writing process sees them (study/mpi.hpp):
/// they ask for blocks and send their rows back. No MPI here, so a plain build needs none.
class RemoteWorkers {
 public:
  virtual ~RemoteWorkers() = default;
  virtual int ranks() const = 0; ///< processes, this one included
  /// Once the file is open: tells every process the first sample still to run.
  virtual void start(std::uint64_t first_sample) = 0;
  /// Never blocks: answers the requests that came in (take(): a block, -1 none left, -2 not
  /// yet) and hands in the blocks that arrived.
  virtual void serve(const std::function<std::int64_t()>& take,
                     const std::function<void(std::uint64_t, std::string)>& deliver) = 0;
  virtual bool all_released() const = 0; ///< every other process told that no block is left
};

/// The whole rows of an existing study file that a resume keeps, each checked to be this
/// sampler's (its form, drawn values and outcome; std::invalid_argument naming the first that is
/// not); the file is cut after the last whole row. Nothing is simulated.
std::uint64_t rows_to_keep(const Sampler& sampler, const std::filesystem::path& csv);

/// Appends every sample the file lacks, in order; returns how many this call ran. Throws
/// std::invalid_argument for a file that exists without `resume`, or that another study wrote.
/// With `remote`, the other processes take blocks too (dynamically, as they finish theirs).
std::uint64_t run_study(const Sampler& sampler, const std::filesystem::path& csv, const StudyOptions& options,
                        const std::function<void(const Progress&)>& progress = {}, RemoteWorkers* remote = nullptr);

struct OutcomeShare {
  std::string outcome;
  std::uint64_t count = 0;
  double fraction = 0;
  Interval interval; ///< Wilson, 95 %
};

struct KeyInfluence {
  std::string key;
  double failure_rank_correlation = 0; ///< Spearman, with "not engaged" (1) over the samples not rejected
  double time_rank_correlation = 0;    ///< Spearman, with the total time over the engaged
};

/// A bin of a figure: where (x), what (y), from how many samples; with a fraction's interval.
struct Bin {
  double x = 0, y = 0;
  std::uint64_t count = 0;
  Interval interval;
};

/// Samples the scatter matrix shows (the first ones not rejected: enough to see a boundary).
inline constexpr std::size_t kScatterSamples = 3000;
/// Bins of the time histogram and of each key's failure fraction (equal-count bins).
inline constexpr std::size_t kTimeBins = 40, kKeyBins = 10;

struct StudySummary {
  std::uint64_t samples = 0;
  std::vector<OutcomeShare> outcomes;     ///< most frequent first
  std::uint64_t engaged = 0;
  /// The verdict: engaged and every design-only constraint (Sampler::constraints()) at its required
  /// margin; of all samples, rejected ones counted as not feasible.
  std::uint64_t feasible = 0;
  Interval feasible_interval;
  std::uint64_t engaged_infeasible = 0; ///< engaged, but a design-only constraint violated (a locking cone among them)
  double mean_total_time_s = 0;           ///< of the engaged
  std::vector<double> total_time_quantiles_s; ///< at kQuantiles, of the engaged
  std::vector<KeyInfluence> influences;   ///< strongest failure correlation first
  /// With plan.margins: per Sampler::constraints() entry, the samples (not rejected) whose margin is
  /// below zero (`outcome` names the constraint), and the smallest margin seen.
  std::vector<OutcomeShare> violations;
  std::vector<double> smallest_margins;
  // For the figures: bounded in size whatever the sample count.
  std::vector<Bin> time_histogram;                  ///< x: bin centre [s], count
  std::vector<std::pair<double, double>> time_cdf;  ///< (total time [s], fraction of the engaged at or below)
  std::vector<std::vector<Bin>> failure_by_key;     ///< plan order; x: the bin's mean value, y: failed fraction
  std::vector<std::vector<double>> scatter;         ///< rows: each key's value, then 1 engaged / 0 not
};

inline constexpr double kQuantiles[] = {0.05, 0.5, 0.95, 0.99};

/// The summary of the file's rows; throws std::invalid_argument when the file is not complete.
StudySummary summarise(const Sampler& sampler, const std::filesystem::path& csv);

} // namespace syncopt::study
