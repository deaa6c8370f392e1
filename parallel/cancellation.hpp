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

/// The process's abandonment of the work in progress: once requested, every engagement
/// simulation ends within a few integrator steps by throwing Cancelled, whatever loop it sits in
/// and whichever thread runs it. For a front end that cannot end its worker threads (Python on
/// Ctrl-C: a report's or a sensitivity's simulations ran on for 8-43 s); a front end that ends the
/// process on an interruption never requests it. The requester discards every result computed
/// while it was requested, and clears it.
class Abandonment {
 public:
  static void request() noexcept { flag().store(true, std::memory_order_relaxed); }
  static void clear() noexcept { flag().store(false, std::memory_order_relaxed); }
  static bool requested() noexcept { return flag().load(std::memory_order_relaxed); }
  static void throw_if_requested() {
    if (requested()) throw Cancelled();
  }

 private:
  static std::atomic<bool>& flag() noexcept {
    static std::atomic<bool> f{false};
    return f;
  }
};

} // namespace syncopt::parallel
