#include "syncopt/study/mpi.hpp"

#include <mpi.h>

#include <cstdlib>
#include <cstring>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>
#include <stdexcept>
#include <string>
#include <vector>

namespace syncopt::study {
namespace {

// Messages: a request for work (one dummy integer), the answer (a block, or -1: none left), and
// a block's rows (its index in the first 8 bytes, then the text).
constexpr int kRequest = 1, kAssign = 2, kRows = 3;

void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

class MpiRemoteWorkers final : public RemoteWorkers {
 public:
  explicit MpiRemoteWorkers(int ranks) : ranks_(ranks) {}
  int ranks() const override { return ranks_; }

  void start(std::uint64_t first_sample) override {
    unsigned long long first = first_sample;
    check(MPI_Bcast(&first, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD), "broadcasting the first sample");
  }

  void serve(const std::function<std::int64_t()>& take, const std::function<void(std::uint64_t, std::string)>& deliver) override {
    for (;;) {
      int flag = 0;
      MPI_Status status;
      check(MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status), "probing");
      if (!flag) break;
      if (status.MPI_TAG == kRequest) {
        long long dummy = 0;
        check(MPI_Recv(&dummy, 1, MPI_LONG_LONG, status.MPI_SOURCE, kRequest, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "receiving a request");
        waiting_.push_back(status.MPI_SOURCE);
      } else if (status.MPI_TAG == kRows) {
        int bytes = 0;
        check(MPI_Get_count(&status, MPI_CHAR, &bytes), "sizing rows");
        std::vector<char> buffer(static_cast<std::size_t>(bytes));
        check(MPI_Recv(buffer.data(), bytes, MPI_CHAR, status.MPI_SOURCE, kRows, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "receiving rows");
        std::uint64_t block = 0;
        std::memcpy(&block, buffer.data(), sizeof block);
        deliver(block, std::string(buffer.begin() + sizeof block, buffer.end()));
      } else {
        throw std::runtime_error("MPI: unexpected message tag " + std::to_string(status.MPI_TAG));
      }
    }
    while (!waiting_.empty()) {
      long long block = take();
      if (block == -2) break; // the writer's window is full: answer later
      check(MPI_Send(&block, 1, MPI_LONG_LONG, waiting_.front(), kAssign, MPI_COMM_WORLD), "assigning a block");
      if (block == -1) ++released_;
      waiting_.erase(waiting_.begin());
    }
  }

  bool all_released() const override { return released_ == ranks_ - 1; }

 private:
  int ranks_;
  int released_ = 0;
  std::vector<int> waiting_;
};

} // namespace

MpiSession::MpiSession() {
  int provided = 0;
  check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks_);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

void MpiSession::abort(int code) const {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::abort(); // not reached
}

std::string broadcast_from_first_rank(const MpiSession& session, const std::string& text) {
  unsigned long long bytes = session.rank() == 0 ? text.size() : 0;
  check(MPI_Bcast(&bytes, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD), "broadcasting a length");
  std::string out = session.rank() == 0 ? text : std::string(bytes, '\0');
  check(MPI_Bcast(out.data(), static_cast<int>(bytes), MPI_CHAR, 0, MPI_COMM_WORLD), "broadcasting text");
  return out;
}

std::string mpi_start_problem() {
  const char* tmpdir = std::getenv("TMPDIR");
  const std::string dir = tmpdir && *tmpdir ? tmpdir : "/tmp";
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    return "the temporary directory " + dir + (tmpdir ? " (TMPDIR)" : "") + " does not exist; Open MPI keeps its session files "
           "there: set TMPDIR to a writable directory";
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    return "the temporary directory " + dir + (tmpdir ? " (TMPDIR)" : "") + " is not writable; Open MPI keeps its session files "
           "there: set TMPDIR to a writable directory";
  // Open MPI's PMIx keeps its data store in files of about 4 MiB (measured: `ulimit -f 4000`
  // fails, 4500 starts); under a smaller file size limit MPI_Init dies on SIGXFSZ with its own
  // text. Twice that is asked for.
  constexpr rlim_t kSessionFileBytes = rlim_t{8} << 20;
  struct rlimit limit {};
  if (::getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY && limit.rlim_cur < kSessionFileBytes)
    return "the file size limit (ulimit -f " + std::to_string(limit.rlim_cur / 1024) + ", in KiB) is below the " +
           std::to_string(kSessionFileBytes / 1024) + " KiB Open MPI's session files need; raise it (ulimit -f " +
           std::to_string(kSessionFileBytes / 1024) + " or more) or remove it (ulimit -f unlimited)";
  return "";
}

std::unique_ptr<RemoteWorkers> mpi_remote_workers(const MpiSession& session) {
  return std::make_unique<MpiRemoteWorkers>(session.ranks());
}

void serve_as_remote(const MpiSession&, const Sampler& sampler, const StudyOptions& options) {
  unsigned long long first = 0;
  check(MPI_Bcast(&first, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD), "receiving the first sample");
  const std::uint64_t block = std::max<std::uint64_t>(1, options.block_samples), total = sampler.samples();
  long long request = 0, assigned = 0;
  check(MPI_Send(&request, 1, MPI_LONG_LONG, 0, kRequest, MPI_COMM_WORLD), "requesting a block");
  for (;;) {
    check(MPI_Recv(&assigned, 1, MPI_LONG_LONG, 0, kAssign, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "receiving a block");
    if (assigned < 0) return;
    // Ask for the next block now, so that its answer is waiting when this one is done.
    check(MPI_Send(&request, 1, MPI_LONG_LONG, 0, kRequest, MPI_COMM_WORLD), "requesting a block");
    const auto b = static_cast<std::uint64_t>(assigned);
    const std::uint64_t from = first + b * block;
    const std::string rows = block_rows(sampler, from, std::min(total, from + block), options.threads);
    std::vector<char> message(sizeof b + rows.size());
    std::memcpy(message.data(), &b, sizeof b);
    std::memcpy(message.data() + sizeof b, rows.data(), rows.size());
    check(MPI_Send(message.data(), static_cast<int>(message.size()), MPI_CHAR, 0, kRows, MPI_COMM_WORLD), "sending rows");
  }
}

} // namespace syncopt::study
