#include "syncopt/apps/progress.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <sys/ioctl.h>
#include <unistd.h>

#include "syncopt/apps/cli_common.hpp"

namespace syncopt::apps {

namespace {

using Clock = std::chrono::steady_clock;

// A terminal's line is redrawn at most 10 times a second; a plain line is written at the first
// report, at each tenth of the run and at least every 5 s between (a log, a CI job: enough to
// see it is alive, few enough to read).
constexpr auto kTerminalPeriod = std::chrono::milliseconds(100);
constexpr auto kLinePeriod = std::chrono::seconds(5);

std::size_t terminal_columns() {
  winsize w{};
  if (::ioctl(STDERR_FILENO, TIOCGWINSZ, &w) == 0 && w.ws_col >= 20) return w.ws_col;
  return 80;
}

std::string seconds_text(double s) {
  std::ostringstream os;
  if (s < 10) os << std::fixed << std::setprecision(1) << s << " s";
  else if (s < 120) os << std::fixed << std::setprecision(0) << s << " s";
  else if (s < 7200) os << std::fixed << std::setprecision(0) << s / 60 << " min";
  else os << std::fixed << std::setprecision(1) << s / 3600 << " h";
  return os.str();
}

std::string rate_text(double per_s) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(per_s < 10 ? 2 : 0) << per_s;
  return os.str();
}

} // namespace

Progress::Mode Progress::mode_for(const CommonOptions& options) {
  if (options.quiet) return Mode::Quiet;
  return ::isatty(STDERR_FILENO) ? Mode::Terminal : Mode::Lines;
}

Progress::Progress(const CommonOptions& options, std::string command, std::size_t total, std::string items)
    : mode_(mode_for(options)), command_(std::move(command)), items_(std::move(items)), total_(total), start_(Clock::now()),
      last_draw_(start_) {}

Progress::~Progress() { finish(); }

std::string Progress::status_text(bool terminal) const {
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(done_ - base_) / elapsed : 0;
  const double fraction = total_ > 0 ? std::min(1.0, static_cast<double>(done_) / static_cast<double>(total_)) : 0;
  std::ostringstream os;
  if (terminal) {
    constexpr int kBar = 24;
    const int filled = static_cast<int>(std::floor(fraction * kBar));
    os << command_ << " [" << std::string(filled, '#') << std::string(kBar - filled, '.') << "] " << std::setw(3)
       << static_cast<int>(std::floor(fraction * 100)) << " % " << done_ << "/" << total_ << " " << items_;
    if (rate > 0) os << ", " << rate_text(rate) << "/s";
    if (done_ < total_ && rate > 0) os << ", " << seconds_text(static_cast<double>(total_ - done_) / rate) << " left";
  } else {
    os << command_ << ": " << done_ << " of " << total_ << " " << items_ << " (" << static_cast<int>(std::floor(fraction * 100)) << " %)";
    if (rate > 0) os << ", " << rate_text(rate) << " per second";
    if (done_ < total_ && rate > 0) os << ", about " << seconds_text(static_cast<double>(total_ - done_) / rate) << " left";
  }
  if (!note_.empty()) os << (terminal ? "  " : "; ") << note_;
  return os.str();
}

void Progress::draw(bool force) {
  if (mode_ == Mode::Quiet || finished_) return;
  const auto now = Clock::now();
  // The first report is shown at once: the run has begun (and a script waiting on it may act).
  // A plain line also for each tenth of the run done: a few long items (solves) each get one.
  const std::size_t tenth = total_ > 0 ? std::min<std::size_t>(10, done_ * 10 / total_) : 0;
  const bool new_tenth = mode_ == Mode::Lines && tenth > tenth_shown_;
  if (!force && reported_ && !new_tenth && now - last_draw_ < (mode_ == Mode::Terminal ? kTerminalPeriod : kLinePeriod)) return;
  reported_ = true;
  tenth_shown_ = tenth;
  last_draw_ = now;
  if (mode_ == Mode::Terminal) {
    std::string line = status_text(true);
    const std::size_t width = terminal_columns() - 1; // never wrap: a wrapped line cannot be redrawn
    if (line.size() > width) line.resize(width);
    std::cerr << "\r\033[K" << line << std::flush;
    drawn_ = true;
  } else if (done_ < total_ || total_ == 0) { // all done: the closing line says it
    std::cerr << status_text(false) << "\n" << std::flush;
  }
}

void Progress::advance(std::size_t n, const std::string& note) {
  std::lock_guard lock(mutex_);
  done_ += n;
  if (!note.empty()) note_ = note;
  draw(false);
}

void Progress::set(std::size_t done, const std::string& note) {
  std::lock_guard lock(mutex_);
  done_ = std::max(done_, done);
  if (!note.empty()) note_ = note;
  draw(false);
}

void Progress::set_total(std::size_t total) {
  std::lock_guard lock(mutex_);
  total_ = std::max(total, done_);
}

void Progress::begin_at(std::size_t done) {
  std::lock_guard lock(mutex_);
  done_ = base_ = done;
}

void Progress::say(const std::string& line) {
  std::lock_guard lock(mutex_);
  if (mode_ == Mode::Quiet) return;
  if (mode_ == Mode::Terminal && drawn_) std::cerr << "\r\033[K";
  std::cerr << line << "\n" << std::flush;
  if (mode_ == Mode::Terminal && drawn_) draw(true);
}

void Progress::finish() {
  std::lock_guard lock(mutex_);
  if (mode_ == Mode::Quiet || finished_) return;
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  std::ostringstream os;
  os << command_ << ": " << done_ << (done_ == total_ ? "" : " of " + std::to_string(total_)) << " " << items_ << " in "
     << seconds_text(elapsed);
  if (done_ > base_ && elapsed > 0) os << " (" << rate_text(static_cast<double>(done_ - base_) / elapsed) << " per second)";
  if (mode_ == Mode::Terminal && drawn_) std::cerr << "\r\033[K";
  std::cerr << os.str() << "\n" << std::flush;
  finished_ = true;
}

commands::RunControl counted_run(const CommonOptions& options, std::optional<Progress>& bar, std::string command, std::string items) {
  commands::RunControl run;
  run.threads = options.threads;
  run.progress = [&options, &bar, command = std::move(command), items = std::move(items)](std::size_t done, std::size_t total,
                                                                                         const std::string& note) {
    if (!bar) bar.emplace(options, command, total, items);
    bar->set_total(total); // a run that learns of more work as it goes (the assumption screen)
    if (done > 0 || !note.empty()) bar->set(done, note);
    if (done == total && total > 0) bar->finish();
  };
  return run;
}

} // namespace syncopt::apps
