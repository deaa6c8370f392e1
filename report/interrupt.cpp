#include "syncopt/report/interrupt.hpp"

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <pthread.h>
#include <set>
#include <string>
#include <thread>
#include <unistd.h>

namespace syncopt::report {

namespace {

std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}
std::set<std::filesystem::path>& registry() {
  static std::set<std::filesystem::path> paths;
  return paths;
}
pid_t running_child = 0; // guarded by registry_mutex()
parallel::CancelToken* stop_token = nullptr; // guarded by registry_mutex(): a StopOnInterrupt's
std::string stop_note;                       // what it keeps
std::atomic<int> stop_signal{0};
std::string& interrupt_note() { // guarded by registry_mutex()
  static std::string note = "nothing was written";
  return note;
}

// The interrupting signals not ignored at startup: a shell ignores SIGINT for a background job
// and nohup SIGHUP, and that choice is kept.
sigset_t interrupt_signals() {
  sigset_t set;
  sigemptyset(&set);
  for (int signal : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction current {};
    if (::sigaction(signal, nullptr, &current) == 0 && current.sa_handler != SIG_IGN) sigaddset(&set, signal);
  }
  return set;
}

const char* signal_name(int signal) { return signal == SIGINT ? "SIGINT" : signal == SIGTERM ? "SIGTERM" : "SIGHUP"; }

// The first signal while a StopOnInterrupt is alive: cancel its token and say so; true if it did.
bool stop_gracefully(int signal) {
  std::lock_guard lock(registry_mutex());
  if (!stop_token || stop_signal != 0) return false;
  stop_signal = signal;
  stop_token->cancel();
  // On a terminal the progress line is cleared first (the line is ours: stderr).
  const std::string message = std::string(::isatty(STDERR_FILENO) ? "\r\033[K" : "") + "syncopt: interrupted (" + signal_name(signal) +
                              "); stopping after the items running now and keeping " + stop_note + " (once more to stop at once)\n";
  (void)!::write(STDERR_FILENO, message.data(), message.size());
  return true;
}

[[noreturn]] void on_interrupt(int signal) {
  std::lock_guard lock(registry_mutex());
  if (running_child > 0) ::kill(-running_child, signal); // its process group
  for (const auto& path : registry()) {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
  const std::string message = std::string("syncopt: interrupted (") + signal_name(signal) + "); " + interrupt_note() + "\n";
  (void)!::write(STDERR_FILENO, message.data(), message.size());
  std::_Exit(128 + signal);
}

} // namespace

void exit_interrupted(int signal) { on_interrupt(signal); }

void install_interrupt_handling() {
  // Past a file size limit (ulimit -f) a write fails with EFBIG instead of killing the process,
  // so it is a write error like a full disk: exit 2, temporaries removed.
  std::signal(SIGXFSZ, SIG_IGN);
  const sigset_t set = interrupt_signals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::thread([set] {
    for (;;) {
      int signal = 0;
      if (sigwait(&set, &signal) != 0) continue;
      if (!stop_gracefully(signal)) on_interrupt(signal);
    }
  }).detach();
}

TemporaryPath::TemporaryPath(std::filesystem::path path) : path_(std::move(path)) {
  std::lock_guard lock(registry_mutex());
  registry().insert(path_);
}

TemporaryPath::~TemporaryPath() {
  std::lock_guard lock(registry_mutex());
  registry().erase(path_);
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored); // a renamed stage is gone already, an exchanged one holds the old set
}

std::unique_lock<std::mutex> hold_interruption() { return std::unique_lock(registry_mutex()); }

void set_interrupt_note(std::string note) {
  std::lock_guard lock(registry_mutex());
  interrupt_note() = std::move(note);
}

StopOnInterrupt::StopOnInterrupt(parallel::CancelToken& token, std::string what_is_kept) {
  std::lock_guard lock(registry_mutex());
  stop_token = &token;
  stop_note = std::move(what_is_kept);
  stop_signal = 0;
}

StopOnInterrupt::~StopOnInterrupt() {
  std::lock_guard lock(registry_mutex());
  stop_token = nullptr;
}

int StopOnInterrupt::signal() const { return stop_signal; }

void set_running_child(pid_t pid) {
  std::lock_guard lock(registry_mutex());
  running_child = pid;
}

} // namespace syncopt::report
