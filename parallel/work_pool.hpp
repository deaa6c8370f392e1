#pragma once
// Independent items of a batch (sweep values, gears, starts) on a pool of worker threads.
// Each item writes only its own result slot, so the output is the same for any thread count.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <thread>
#include <vector>

#include "syncopt/parallel/threads.hpp"

namespace syncopt::parallel {

/// All cores (at least one): the default of every `--threads`.
inline int default_threads() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

/// job(i) for every i in [0, n) on min(threads, n) workers, items taken in index order. If jobs
/// throw, the exception of the lowest index is rethrown once every worker has stopped.
inline void run_parallel(std::size_t n, int threads, const std::function<void(std::size_t)>& job) {
  if (n == 0) return; // no workers to start (and none "less one")
  std::vector<std::exception_ptr> errors(n);
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < n; i = next++) {
      try {
        job(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  const std::size_t workers = std::min<std::size_t>(n, static_cast<std::size_t>(std::max(1, threads)));
  run_workers(workers - 1, worker); // the calling thread works too
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}

} // namespace syncopt::parallel
