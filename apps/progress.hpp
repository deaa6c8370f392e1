#pragma once
// How far a long run is, on stderr (docs/commands.md "Progress"): on a terminal one line
// rewritten in place (bar, %, items, rate, time left, a note); else a plain line at the start,
// at each tenth and every 5 s, and one at the end; nothing with --quiet. Results never go here.

#include <chrono>
#include <cstddef>
#include <mutex>
#include <optional>
#include <string>

#include "syncopt/commands/run_control.hpp"

namespace syncopt::apps {

struct CommonOptions;

class Progress {
 public:
  /// `command` starts each line ("sweep"); `items` names what is counted ("values", "solves").
  Progress(const CommonOptions& options, std::string command, std::size_t total, std::string items);
  ~Progress(); ///< ends the line (finish())
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// `n` more items done; `note` (if not empty) replaces the line's note. Thread-safe.
  void advance(std::size_t n = 1, const std::string& note = {});
  /// `done` items in all (not below the count so far); thread-safe.
  void set(std::size_t done, const std::string& note = {});
  /// The count the run now expects (a run that learns of more work as it goes: the assumption
  /// screen's re-checked ends); never below the items done. Thread-safe.
  void set_total(std::size_t total);
  /// Items done before this run (a resumed study): counted as done, left out of the rate.
  void begin_at(std::size_t done);
  /// A line that stays (a solve's result), printed above the progress line. Thread-safe.
  void say(const std::string& line);
  /// The closing line ("sweep: 401 values in 1.2 s"), once; later calls do nothing.
  void finish();

  enum class Mode { Quiet, Terminal, Lines };
  /// The mode for stderr as it is now: Quiet with --quiet, Terminal on a tty, else Lines.
  static Mode mode_for(const CommonOptions& options);

 private:
  void draw(bool force); // under mutex_
  std::string status_text(bool terminal) const;

  Mode mode_;
  std::string command_, items_, note_;
  std::size_t total_, done_ = 0, base_ = 0, tenth_shown_ = 0;
  std::chrono::steady_clock::time_point start_, last_draw_;
  bool drawn_ = false, finished_ = false, reported_ = false;
  std::mutex mutex_;
};

/// A command's RunControl as the CLI runs it: --threads, and progress on `bar`, made when the
/// counted work begins (`command` starts its lines, `items` names what it counts) and finished
/// with its last item. The caller keeps `bar` alive over the run.
commands::RunControl counted_run(const CommonOptions& options, std::optional<Progress>& bar, std::string command, std::string items);

} // namespace syncopt::apps
