#include "syncopt/report/gnuplot.hpp"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <iostream>
#include <sstream>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "syncopt/report/interrupt.hpp"

namespace syncopt::report {

namespace {

// The executable `name` on PATH, or "" when there is none.
std::string find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path && *path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

// fork + exec, stdout and stderr to `log`, stdin from /dev/null, in `cwd`; the exit status.
int run_child(const std::string& program, const std::vector<std::string>& args, const std::string& cwd,
              const std::string& log) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  // Blocked here, so the child cannot be interrupted before it is registered.
  auto lock = hold_interruption();
  const pid_t pid = ::fork();
  if (pid < 0) return -1;
  if (pid == 0) { // only async-signal-safe calls until exec
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr); // gnuplot must see the signals we forward
    ::setpgid(0, 0);                            // its own group: interruption stops all of it
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) ::signal(sig, SIG_DFL); // not ignored, as from a background job
    const int in = ::open("/dev/null", O_RDONLY);
    const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (::chdir(cwd.c_str()) != 0 || in < 0 || out < 0) ::_exit(127);
    ::dup2(in, 0);
    ::dup2(out, 1);
    ::dup2(out, 2);
    ::execv(program.c_str(), argv.data());
    ::_exit(127);
  }
  lock.unlock();
  set_running_child(pid);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  set_running_child(0);
  return status;
}

std::string tail_of(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

} // namespace

std::string gnuplot_quote(std::string_view text) {
  std::string out = "'";
  for (char ch : text) {
    if (ch == '\'') out += "''";
    else if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) out += ' ';
    else out += ch;
  }
  return out + "'";
}

namespace {

// The width of an average character of the figures' sans font (DejaVu Sans, as pngcairo and a
// browser draw it) is about 0.6 of its size; 0.7 leaves room for wide letters and capitals.
constexpr double kCharWidthPerPt = 0.7;
constexpr int kFontPt = 10, kTitleFontPt = 11;

} // namespace

std::string begin_figure(std::string_view stem, std::string_view ext, Canvas canvas) {
  const std::string size = " size " + std::to_string(canvas.width_px) + "," + std::to_string(canvas.height_px);
  const std::string font = " font 'sans," + std::to_string(kFontPt) + "'";
  const std::string terminal = ext == "svg" ? "svg" + size + " dynamic" : "pngcairo" + size;
  return "set terminal " + terminal + " noenhanced" + font + "\nset output " + gnuplot_quote(std::string(stem) + "." + std::string(ext)) + "\n";
}

std::vector<std::string> wrap_words(std::string_view text, std::size_t chars) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t space = text.find(' ', at);
    const std::string_view word = text.substr(at, space == std::string_view::npos ? std::string_view::npos : space - at);
    if (!word.empty()) {
      if (!line.empty() && line.size() + 1 + word.size() > chars) {
        lines.push_back(line);
        line.clear();
      }
      line += (line.empty() ? "" : " ") + std::string(word);
    }
    if (space == std::string_view::npos) break;
    at = space + 1;
  }
  if (!line.empty() || lines.empty()) lines.push_back(line);
  return lines;
}

std::string title_command(std::string_view title, Canvas canvas, double plot_left_px) {
  // Centred over the plot area (from plot_left_px to ~20 px before the right edge): the room is
  // twice the distance from that centre to the nearer edge, less 20 px.
  const double centre = 0.5 * (plot_left_px + canvas.width_px - 20.0);
  const double usable_px = std::max(100.0, 2 * std::min(centre, canvas.width_px - centre) - 20.0);
  const auto chars = static_cast<std::size_t>(usable_px / (kCharWidthPerPt * kTitleFontPt));
  std::string expression;
  for (const std::string& line : wrap_words(title, chars)) expression += (expression.empty() ? "" : ".\"\\n\".") + gnuplot_quote(line);
  return "set title " + expression + " font '," + std::to_string(kTitleFontPt) + "'\n";
}

namespace {

// syncopt_plot_<pid>_* directories of processes that no longer exist (killed with SIGKILL, say).
void remove_stale_plot_directories() {
  std::error_code ec;
  const std::filesystem::path tmp = std::filesystem::temp_directory_path(ec);
  if (ec) return;
  const std::string prefix = "syncopt_plot_";
  for (const auto& e : std::filesystem::directory_iterator(tmp, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::size_t end = name.find('_', prefix.size());
    if (end == std::string::npos || end == prefix.size()) continue;
    const std::string digits = name.substr(prefix.size(), end - prefix.size());
    if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(digits));
    struct stat st {};
    if (::lstat(e.path().c_str(), &st) != 0 || st.st_uid != ::getuid() || !S_ISDIR(st.st_mode)) continue; // only our own
    if (::kill(pid, 0) != 0 && errno == ESRCH) std::filesystem::remove_all(e.path(), ec);
  }
}

} // namespace

std::vector<Figure> run_gnuplot(const std::string& script, const std::string& data_name, const std::string& data,
                                const std::vector<std::string>& outputs) {
  std::vector<Figure> figures;
  const std::string gnuplot = find_on_path("gnuplot");
  if (gnuplot.empty()) {
    std::cerr << "syncopt: warning: gnuplot is not on PATH; no figures written\n";
    return figures;
  }
  remove_stale_plot_directories();
  // The process id in the name lets a later run remove what a killed one left behind.
  std::string pattern = (std::filesystem::temp_directory_path() / ("syncopt_plot_" + std::to_string(::getpid()) + "_XXXXXX")).string();
  if (!::mkdtemp(pattern.data())) {
    std::cerr << "syncopt: warning: cannot create a temporary directory for gnuplot (" << std::strerror(errno)
              << "); no figures written\n";
    return figures;
  }
  const TemporaryPath dir{std::filesystem::path(pattern)};
  for (const auto& [name, text] : {std::pair{data_name, data}, std::pair{std::string("plot.gp"), script}}) {
    std::ofstream file(dir.path() / name, std::ios::binary);
    file << text;
    file.close();
    if (!file) { // a full disk or a file size limit (SIGXFSZ is ignored, so the write fails instead)
      std::cerr << "syncopt: warning: cannot write gnuplot's input in " << dir.path().string() << " (" << std::strerror(errno)
                << "); no figures written\n";
      return figures;
    }
  }
  const std::string log = (dir.path() / "gnuplot.log").string();
  const int status = run_child(gnuplot, {"gnuplot", "plot.gp"}, dir.path().string(), log);
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    if (sig == SIGINT || sig == SIGTERM || sig == SIGHUP) exit_interrupted(sig); // Ctrl-C reached the group
    std::cerr << "syncopt: warning: gnuplot was stopped by signal " << WTERMSIG(status) << "; no figures written\n";
    return figures;
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::cerr << "syncopt: warning: gnuplot failed (exit status " << (WIFEXITED(status) ? WEXITSTATUS(status) : -1)
              << "): " << (tail_of(log).empty() ? std::string("no output") : tail_of(log)) << "; no figures written\n";
    return figures;
  }
  for (const std::string& name : outputs) {
    std::ifstream in(dir.path() / name, std::ios::binary);
    std::ostringstream content;
    content << in.rdbuf();
    if (content.str().empty()) continue;
    const bool svg = name.size() > 4 && name.compare(name.size() - 4, 4, ".svg") == 0;
    figures.push_back({name, svg ? hypertext_as_titles(content.str()) : content.str()});
  }
  return figures;
}

std::string hypertext_as_titles(const std::string& svg) {
  // gnuplot 5.4 writes `<g onmousemove="gnuplot_svg.showHypertext(evt,'TEXT')" onmouseout="..."><title> </title>`.
  static const std::string open = "<g onmousemove=\"gnuplot_svg.showHypertext(evt,'", middle = "')\" onmouseout=\"gnuplot_svg.hideHypertext()\"><title> </title>";
  std::string out;
  std::size_t at = 0;
  for (std::size_t found; (found = svg.find(open, at)) != std::string::npos;) {
    const std::size_t end = svg.find(middle, found + open.size());
    if (end == std::string::npos) break;
    out += svg.substr(at, found - at) + "<g><title>" + svg.substr(found + open.size(), end - found - open.size()) + "</title>";
    at = end + middle.size();
  }
  return out + svg.substr(at);
}

} // namespace syncopt::report
