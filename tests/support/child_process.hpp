#pragma once
// syncopt started as a child process without a shell (fork and execv, once for every test that
// signals, limits or watches a run), and its exit code.

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace syncopt::test {

struct ChildRun {
  explicit ChildRun(std::vector<std::string> arguments, std::filesystem::path out = "/dev/null", std::filesystem::path err = "/dev/null")
      : args(std::move(arguments)), stdout_file(std::move(out)), stderr_file(std::move(err)) {}
  std::vector<std::string> args;                                   ///< after the program's name
  std::filesystem::path stdout_file, stderr_file;
  std::vector<std::pair<std::string, std::string>> environment;    ///< set in the child
  long file_size_limit_bytes = 0;                                  ///< RLIMIT_FSIZE (0: none); SIGXFSZ ignored, so a write fails with EFBIG
};

/// Starts SYNCOPT_EXE with SIGINT, SIGTERM and SIGHUP at their defaults (whoever runs the tests
/// may ignore SIGINT, as a shell does for a background job).
inline pid_t start_syncopt(const ChildRun& run) {
  const pid_t child = ::fork();
  if (child != 0) return child;
  for (int s : {SIGINT, SIGTERM, SIGHUP}) ::signal(s, SIG_DFL);
  for (const auto& [name, value] : run.environment) ::setenv(name.c_str(), value.c_str(), 1);
  if (run.file_size_limit_bytes > 0) {
    const rlimit limit{static_cast<rlim_t>(run.file_size_limit_bytes), static_cast<rlim_t>(run.file_size_limit_bytes)};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    ::signal(SIGXFSZ, SIG_IGN);
  }
  if (!std::freopen(run.stdout_file.c_str(), "w", stdout) || !std::freopen(run.stderr_file.c_str(), "w", stderr)) std::_Exit(126);
  std::vector<std::string> words = run.args;
  std::vector<char*> argv{const_cast<char*>("syncopt")};
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  ::execv(SYNCOPT_EXE, argv.data());
  std::_Exit(127);
}

/// The child's exit code; -1 when a signal ended it.
inline int wait_exit(pid_t child) {
  int status = 0;
  ::waitpid(child, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

} // namespace syncopt::test
