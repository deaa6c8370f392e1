#pragma once
// Worker threads where the system may refuse some (an address-space or process limit): the work
// goes on with the threads it got, never an abort. One cap on thread counts for every front end
// (the CLI's --threads, Python's threads=).

#include <cstddef>
#include <algorithm>
#include <condition_variable>
#include <cstdio>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

namespace syncopt::parallel {

inline constexpr int kMaxThreads = 256;

/// Up to `count` threads running `worker`; fewer when the system refuses one (said once on
/// stderr). A refusal means the process is at a limit (address space, processes), so at most
/// half of the threads it did start, and no more than the cores, go on: the others end at once,
/// before any work, leaving their stacks' room to the work itself (SUNDIALS 6.4 dereferences a
/// failed allocation, so the work must not run at the limit).
inline std::vector<std::thread> start_threads(std::size_t count, const std::function<void()>& worker) {
  struct Gate { // shared with the threads: it outlives this call
    std::mutex m;
    std::condition_variable go;
    bool decided = false;
    std::size_t allowed = 0;
  };
  const auto gate = std::make_shared<Gate>();
  std::vector<std::thread> pool;
  pool.reserve(count);
  std::string refusal;
  for (std::size_t t = 0; t < count; ++t) {
    try {
      pool.emplace_back([gate, t, worker] {
        {
          std::unique_lock lock(gate->m);
          gate->go.wait(lock, [&] { return gate->decided; });
          if (t >= gate->allowed) return;
        }
        worker();
      });
    } catch (const std::system_error& e) {
      refusal = e.what();
      break;
    }
  }
  const std::size_t started = pool.size();
  {
    std::lock_guard lock(gate->m);
    const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
    gate->allowed = refusal.empty() ? started : std::min(started / 2, cores);
    gate->decided = true;
  }
  gate->go.notify_all();
  if (!refusal.empty()) {
    for (std::size_t t = gate->allowed; t < started; ++t) pool[t].join();
    pool.resize(gate->allowed);
    std::fprintf(stderr, "syncopt: note: the system started %zu of %zu worker threads (%s); going on with %zu, leaving room for the work\n",
                 started, count, refusal.c_str(), pool.size());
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
