#pragma once
// A stop request from outside a long loop (Python's signal check, a front end's Ctrl-C): set
// once, read between items; the loop ends by throwing Cancelled, which its caller turns into the
// front end's answer (KeyboardInterrupt in Python). No item is cut in half.

#include <atomic>
#include <stdexcept>

namespace syncopt::parallel {

class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("cancelled") {}
};

class CancelToken {
 public:
  void cancel() noexcept { flag_.store(true, std::memory_order_relaxed); }
  bool cancelled() const noexcept { return flag_.load(std::memory_order_relaxed); }
  void throw_if_cancelled() const {
    if (cancelled()) throw Cancelled();
  }

 private:
  std::atomic<bool> flag_{false};
};

} // namespace syncopt::parallel
