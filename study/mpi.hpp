#pragma once
// A study over MPI ranks (built with SYNCOPT_MPI=ON). Rank 0 opens the file, writes every row in
// sample order and works like any other rank; every rank asks rank 0 for its next block of
// samples as it finishes one (dynamic balancing: failing samples end early, so equal shares would
// not be equal work) and sends the block's rows back. Rows are the same text whoever computes
// them, so the file is byte for byte that of a one-process run. Only each process's main thread
// calls MPI (MPI_THREAD_FUNNELED).

#include <memory>
#include <string>

#include "syncopt/study/runner.hpp"

namespace syncopt::study {

class MpiSession {
 public:
  MpiSession();  ///< MPI_Init_thread; as a singleton when not started by mpirun
  ~MpiSession(); ///< MPI_Finalize
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int ranks() const { return ranks_; }
  /// Ends every rank with `code` (a rank that failed cannot leave the others waiting).
  [[noreturn]] void abort(int code) const;

 private:
  int rank_ = 0, ranks_ = 1;
};

/// Rank 0's `text` on every rank (a collective call: every rank makes it).
std::string broadcast_from_first_rank(const MpiSession& session, const std::string& text);

/// Why Open MPI could not start here (its session directory needs a writable TMPDIR, its
/// session files a file size limit of 8 MiB or more), in our words; empty when it can. Checked before MPI_Init, which would end the process with its own text.
std::string mpi_start_problem();

/// Rank 0's view of ranks 1..n-1, for run_study.
std::unique_ptr<RemoteWorkers> mpi_remote_workers(const MpiSession& session);

/// Ranks 1..n-1: ask rank 0 for blocks, run each on `options.threads`, send the rows back, until
/// rank 0 has none left.
void serve_as_remote(const MpiSession& session, const Sampler& sampler, const StudyOptions& options);

} // namespace syncopt::study
