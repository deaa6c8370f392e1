#pragma once
// Worker threads where the system may refuse some (an address-space or process limit): the work
// goes on with the threads it got, never an abort. One cap on thread counts for every front end
// (the CLI's --threads, Python's threads=).

#include <cstddef>
#include <cstdio>
#include <functional>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

namespace syncopt::parallel {

inline constexpr int kMaxThreads = 256;

/// Up to `count` threads running `worker`; fewer when the system refuses one (said once on stderr).
inline std::vector<std::thread> start_threads(std::size_t count, const std::function<void()>& worker) {
  std::vector<std::thread> pool;
  pool.reserve(count);
  for (std::size_t t = 0; t < count; ++t) {
    try {
      pool.emplace_back(worker);
    } catch (const std::system_error& e) {
      std::fprintf(stderr, "syncopt: note: the system started %zu of %zu worker threads (%s); going on with those\n", pool.size(),
                   count, e.what());
      break;
    }
  }
  return pool;
}

/// `worker` on the calling thread and on up to `extra` more; returns when all have returned.
inline void run_workers(std::size_t extra, const std::function<void()>& worker) {
  std::vector<std::thread> pool = start_threads(extra, worker);
  worker();
  for (std::thread& t : pool) t.join();
}

} // namespace syncopt::parallel
