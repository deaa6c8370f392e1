#pragma once
// Interruption (SIGINT, SIGTERM, SIGHUP) without half-written results: the signals are blocked
// in every thread and taken by one thread with sigwait, which stops the running child process,
// removes every registered temporary path and exits 128 + signal (130 for Ctrl-C).

#include <filesystem>
#include <mutex>
#include <string>
#include <sys/types.h>

#include "syncopt/parallel/cancellation.hpp"

namespace syncopt::report {

/// Call once, first thing in main(), before any thread starts.
void install_interrupt_handling();

/// A temporary file or directory removed when it goes out of scope or the run is interrupted.
class TemporaryPath {
 public:
  explicit TemporaryPath(std::filesystem::path path);
  ~TemporaryPath();
  TemporaryPath(const TemporaryPath&) = delete;
  TemporaryPath& operator=(const TemporaryPath&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// Held while a temporary path is renamed into place, so that an interruption removes either
/// the temporary or nothing, never half a swap.
std::unique_lock<std::mutex> hold_interruption();

/// Ends the run as an interruption by `signal` would (a child stopped by Ctrl-C means the user
/// pressed it): temporaries removed, exit 128 + signal.
[[noreturn]] void exit_interrupted(int signal);

/// What an interruption says was kept (default: "nothing was written"); a command that keeps
/// finished work as it goes (study) says where it is and how to go on.
void set_interrupt_note(std::string note);

/// While one is alive, the first interruption cancels its token instead of ending the run: the
/// command stops at its next item, keeps and writes what is finished (marked partial) and exits
/// 128 + signal (exit_code()). A second interruption ends the run at once, as without one.
class StopOnInterrupt {
 public:
  explicit StopOnInterrupt(parallel::CancelToken& token, std::string what_is_kept);
  ~StopOnInterrupt();
  StopOnInterrupt(const StopOnInterrupt&) = delete;
  StopOnInterrupt& operator=(const StopOnInterrupt&) = delete;
  /// The signal that cancelled the token, 0 while none has.
  int signal() const;
  bool interrupted() const { return signal() != 0; }
  int exit_code() const { return 128 + signal(); }
};

/// The child process to stop on interruption (0: none).
void set_running_child(pid_t pid);

} // namespace syncopt::report
