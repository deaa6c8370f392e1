#pragma once
// Independent items of a batch (sweep values, gears, starts) on a pool of worker threads.
// Each item writes only its own result slot, so the output is the same for any thread count.

#include <cstddef>
#include <functional>

namespace syncopt::apps {

/// All cores (at least one): the default of every `--threads`.
int default_threads();

/// job(i) for every i in [0, n) on min(threads, n) workers, items taken in index order. If jobs
/// throw, the exception of the lowest index is rethrown once every worker has stopped.
void run_parallel(std::size_t n, int threads, const std::function<void(std::size_t)>& job);

} // namespace syncopt::apps
