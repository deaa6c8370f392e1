#include "apps/work_pool.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <vector>

#include "parallel/threads.hpp"

namespace syncopt::apps {

int default_threads() { return std::max(1u, std::thread::hardware_concurrency()); }

void run_parallel(std::size_t n, int threads, const std::function<void(std::size_t)>& job) {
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
  parallel::run_workers(workers - 1, worker); // the calling thread works too
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}

} // namespace syncopt::apps
