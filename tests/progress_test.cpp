// Issue 26: progress on stderr (one updating line on a terminal, plain lines into a pipe,
// nothing with --quiet) and work that survives Ctrl-C (sweep, optimise, pareto keep what is
// finished, marked partial, exit 130; optimise --resume goes on from the recorded evaluations).

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <poll.h>
#include <pty.h>
#include <cstdio>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include <nlohmann/json.hpp>

#include "syncopt/tests/support/child_process.hpp"
#include "syncopt/tests/support/run_cli.hpp"

namespace fs = std::filesystem;
using namespace syncopt::test;

namespace {

// execv's argument vector from words (no shell).
std::vector<char*> argv_of(std::vector<std::string>& words) {
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  return argv;
}

// Runs syncopt with stderr on a pseudo-terminal (stdout into `stdout_file`); returns what the
// terminal received, and the exit code.
std::pair<std::string, int> run_on_terminal(std::vector<std::string> args, const fs::path& stdout_file) {
  std::vector<std::string> words = {"syncopt"};
  words.insert(words.end(), args.begin(), args.end());
  int master = -1;
  winsize size{};
  size.ws_col = 160, size.ws_row = 40;
  const pid_t child = ::forkpty(&master, nullptr, nullptr, &size);
  if (child == 0) {
    const int out = ::open(stdout_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(out, STDOUT_FILENO);
    std::vector<char*> argv = argv_of(words);
    ::execv(SYNCOPT_EXE, argv.data());
    std::_Exit(127);
  }
  std::string seen;
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(master, buffer, sizeof buffer);
    if (n <= 0) break; // EIO once the child has closed the terminal
    seen.append(buffer, static_cast<std::size_t>(n));
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ::close(master);
  return {seen, WIFEXITED(status) ? WEXITSTATUS(status) : -1};
}

// Starts syncopt with stderr into `stderr_file` and stdout into `stdout_file`.
pid_t start(std::vector<std::string> args, const fs::path& stdout_file, const fs::path& stderr_file) {
  return start_syncopt(ChildRun(std::move(args), stdout_file, stderr_file));
}

// Waits (at most 60 s) until `file` holds `marker`: an event of the run, not a guessed time.
bool wait_for(const fs::path& file, const std::string& marker) {
  for (int i = 0; i < 6000; ++i) {
    if (read_text(file).find(marker) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}


// A command line with more arguments after it.
std::vector<std::string> joined(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

} // namespace

TEST(ProgressLine, OnATerminalOneLineIsRedrawnInPlace) {
  const fs::path dir = scratch_dir("progress_tty");
  const auto [seen, code] =
      run_on_terminal({"sweep", "--param", "cone.angle_deg", "--from", "6", "--to", "10", "--steps", "1000", "--threads", "1"}, dir / "out.txt");
  EXPECT_EQ(code, 0) << seen;
  // Redrawn: carriage return and erase-line, a bar with its percentage and count; one line
  // only, ended once by the closing line (the terminal writes \r\n for it).
  EXPECT_GE(count_of(seen, "\r\033[K"), 2u) << seen;
  EXPECT_NE(seen.find("sweep ["), std::string::npos) << seen;
  EXPECT_NE(seen.find(" %"), std::string::npos) << seen;
  EXPECT_NE(seen.find("/1000 values of cone.angle_deg"), std::string::npos) << seen;
  EXPECT_EQ(count_of(seen, "\n"), 1u) << seen;
  EXPECT_NE(seen.find("sweep: 1000 values of cone.angle_deg in "), std::string::npos) << seen;
  // The results are not on the terminal's progress stream.
  EXPECT_NE(read_text(dir / "out.txt").find("sweep of cone.angle_deg"), std::string::npos);
  fs::remove_all(dir);
}

// Issue 40 section 6: check --out's report phase counts its items, and Ctrl-C there keeps the
// finished check (check.json marked partial, check.txt, its tables) instead of nothing.
TEST(Progress, CheckOutsReportPhaseCountsItsItemsAndCtrlCKeepsTheFinishedCheck) {
  const fs::path dir = scratch_dir("progress_check_report");
  const std::string dct6 = (fs::path(SYNCOPT_CASES_DIR) / "dct6.toml").string();
  const CliResult whole = run_cli("--case '" + dct6 + "' check --gear 4 --out '" + (dir / "whole").string() + "'", dir);
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  EXPECT_NE(whole.err.find("check --out: 2 report items (sensitivities, design windows) in "), std::string::npos) << whole.err;
  const fs::path err = dir / "err.txt", out = dir / "cut";
  const pid_t child = start({"--case", dct6, "check", "--gear", "4", "--threads", "1", "--out", out.string()}, dir / "out.txt", err);
  ASSERT_TRUE(wait_for(err, "writing the report")) << read_text(err);
  ::kill(child, SIGINT);
  EXPECT_EQ(wait_exit(child), 130) << read_text(err);
  EXPECT_NE(read_text(err).find("check interrupted in its report: the finished check is in"), std::string::npos) << read_text(err);
  const nlohmann::json partial = nlohmann::json::parse(read_text(out / "check.json"));
  EXPECT_TRUE(partial.contains("partial"));
  const nlohmann::json full = nlohmann::json::parse(read_text(dir / "whole" / "check.json"));
  EXPECT_EQ(partial.at("gears"), full.at("gears")) << "the finished check, whole";
  EXPECT_EQ(read_text(out / "check.txt"), read_text(dir / "out.txt"));
  EXPECT_TRUE(fs::exists(out / "check_margins.csv"));
  EXPECT_FALSE(fs::exists(out / "report.html"));
  fs::remove_all(dir);
}

TEST(Progress, IntoAPipePlainLinesWithoutControlCharacters) {
  const fs::path dir = scratch_dir("progress_pipe");
  const CliResult r = run_cli("sweep --param cone.angle_deg --from 6 --to 10 --steps 41 --threads 1 --out '" + (dir / "s").string() + "'", dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\033'), std::string::npos) << r.err;
  // The first report at once, then the closing line, and one line for the files.
  EXPECT_NE(r.err.find("sweep: 1 of 41 values of cone.angle_deg (2 %)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("sweep: 41 values of cone.angle_deg in "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(" files to " + (dir / "s").string() + " (--verbose lists them)"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("41 of 41"), std::string::npos) << r.err; // the closing line says it
  fs::remove_all(dir);
}

TEST(Progress, QuietSaysNothingButWarningsAndErrors) {
  const fs::path dir = scratch_dir("progress_quiet");
  const CliResult r = run_cli("--quiet sweep --param cone.angle_deg --values 7,8 --out '" + (dir / "s").string() + "'", dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_TRUE(fs::exists(dir / "s" / "sweep.json"));
  const CliResult bad = run_cli("--quiet sweep --param cone.angle_deg --values 7,nan", dir);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("cone.angle_deg=nan"), std::string::npos) << bad.err;
  const CliResult both = run_cli("--quiet --verbose sweep --param cone.angle_deg --values 7", dir);
  EXPECT_EQ(both.exit_code, 2) << both.err;
  fs::remove_all(dir);
}

// Issue 36 item 15: the assumption screen learns of its confirmations as it goes; its count
// never passes its total ("151 of 142 evaluations"), and the closing line has no "of".
TEST(Progress, ACountNeverPassesItsTotal) {
  const fs::path dir = scratch_dir("progress_growing");
  const CliResult r = run_cli("assumptions --threads 1", dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::size_t lines = 0;
  std::istringstream in(r.err);
  for (std::string line; std::getline(in, line);) {
    std::size_t done = 0, total = 0;
    if (std::sscanf(line.c_str(), "assumptions: %zu of %zu evaluations", &done, &total) != 2) continue;
    ++lines;
    EXPECT_LE(done, total) << line;
  }
  EXPECT_GE(lines, 2u) << r.err;
  const std::size_t last = r.err.rfind("assumptions: ");
  ASSERT_NE(last, std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(" of ", last), std::string::npos) << r.err.substr(last);
  fs::remove_all(dir);
}

TEST(Cancellation, SweepKeepsTheSimulatedValuesMarkedPartial) {
  const fs::path dir = scratch_dir("sweep_interrupt");
  const pid_t child = start({"sweep", "--param", "cone.angle_deg", "--from", "6", "--to", "10", "--steps", "1000", "--threads", "1",
                             "--json", "--out", (dir / "s").string()},
                            dir / "out.json", dir / "err.txt");
  ASSERT_TRUE(wait_for(dir / "err.txt", "sweep: 1 of 1000")) << read_text(dir / "err.txt");
  ::kill(child, SIGINT);
  EXPECT_EQ(wait_exit(child), 130);
  const std::string err = read_text(dir / "err.txt");
  EXPECT_NE(err.find("interrupted (SIGINT); stopping after the items running now"), std::string::npos) << err;
  // One thread: the values not run are the range's tail, said as a range (not up to 999 values on a line).
  EXPECT_NE(err.find("values simulated, written to " + (dir / "s").string() + " marked partial; to run the rest: --from "), std::string::npos)
      << err;
  EXPECT_NE(err.find(" --to 10 --steps "), std::string::npos) << err;
  for (const fs::path& file : {dir / "out.json", dir / "s" / "sweep.json"}) {
    const auto j = nlohmann::json::parse(read_text(file));
    EXPECT_TRUE(j.at("partial").get<bool>());
    const std::size_t done = j.at("points").size(), rest = j.at("not_run").size();
    EXPECT_GE(done, 1u);
    EXPECT_GE(rest, 1u);
    EXPECT_EQ(done + rest, 1000u);
  }
  // The CSV holds the same simulated values: a header and one row each.
  const std::string csv = read_text(dir / "s" / "sweep.csv");
  EXPECT_EQ(count_of(csv, "\n"), nlohmann::json::parse(read_text(dir / "out.json")).at("points").size() + 1);
  fs::remove_all(dir);
}

// The resumed run answers every recorded point from the record and ends with the optimum an
// uninterrupted run finds: the same design, objective and evaluation count.
TEST(Interruption, OptimiseKeepsItsEvaluationsAndResumeEndsAsAnUninterruptedRun) {
  const fs::path dir = scratch_dir("optimise_interrupt");
  const std::string dct6 = std::string(SYNCOPT_CASES_DIR) + "/dct6.toml";
  // The mean over the envelope: some 10 s, time to interrupt it.
  const std::vector<std::string> options = {"--case", dct6, "optimise", "--gear", "4", "--objective", "mean", "--solver", "nlopt",
                                            "--threads", "1", "--json"};
  auto with = [&](const std::vector<std::string>& more) { return joined(options, more); };
  const pid_t whole = start(with({}), dir / "whole.json", dir / "whole_err.txt");

  const fs::path out = dir / "o";
  const pid_t child = start(with({"--out", out.string()}), dir / "partial.json", dir / "err.txt");
  ASSERT_TRUE(wait_for(dir / "err.txt", "evaluations, best feasible mean time")) << read_text(dir / "err.txt");
  ::kill(child, SIGINT);
  EXPECT_EQ(wait_exit(child), 130);
  const std::string err = read_text(dir / "err.txt");
  EXPECT_NE(err.find("optimise interrupted: 0 of 1 solves finished, written to " + out.string() + " marked partial with "), std::string::npos)
      << err;
  EXPECT_NE(err.find("the same command with --resume goes on from them"), std::string::npos) << err;
  const auto partial = nlohmann::json::parse(read_text(out / "optimise.json"));
  EXPECT_TRUE(partial.at("partial").get<bool>());
  EXPECT_EQ(partial.at("unfinished").at(0).at("gear"), 4);
  EXPECT_EQ(nlohmann::json::parse(read_text(dir / "partial.json")), partial);
  const std::string log = read_text(out / "resume_gear4_nlopt_cones1.evaluations");
  const std::size_t recorded = count_of(log, "\n") - 1;
  EXPECT_GE(recorded, 1u) << log;

  // Records of other options are refused, naming the difference, with nothing changed.
  const CliResult other = run_cli("--case '" + dct6 + "' optimise --gear 4 --objective mean --solver nlopt --seed 2 --out '" + out.string() +
                                      "' --resume", dir);
  EXPECT_EQ(other.exit_code, 2) << other.err;
  EXPECT_NE(other.err.find("was interrupted with another case or options (seed 1 there, seed 2 now)"), std::string::npos) << other.err;
  const CliResult no_out = run_cli("optimise --gear 4 --resume", dir);
  EXPECT_EQ(no_out.exit_code, 2) << no_out.err;
  EXPECT_NE(no_out.err.find("give --out DIR"), std::string::npos) << no_out.err;
  EXPECT_EQ(read_text(out / "resume_gear4_nlopt_cones1.evaluations"), log);
  // A FIFO in a record's place is refused at once (issue 36 item 14: the read blocked for ever).
  const fs::path fifo_dir = dir / "fifo";
  fs::copy(out, fifo_dir, fs::copy_options::recursive);
  fs::remove(fifo_dir / "resume_gear4_nlopt_cones1.evaluations");
  ASSERT_EQ(::mkfifo((fifo_dir / "resume_gear4_nlopt_cones1.evaluations").c_str(), 0600), 0);
  const CliResult fifo = run_cli("--case '" + dct6 + "' optimise --gear 4 --objective mean --solver nlopt --out '" + fifo_dir.string() +
                                     "' --resume", dir);
  EXPECT_EQ(fifo.exit_code, 2) << fifo.err;
  EXPECT_NE(fifo.err.find("resume_gear4_nlopt_cones1.evaluations is not a regular file"), std::string::npos) << fifo.err;

  // The defaults spelt out are the same run (issue 36 item 15: `--algorithm cobyla` was refused).
  const pid_t resumed = start(with({"--out", out.string(), "--resume", "--algorithm", "cobyla", "--seed", "1", "--starts", "1"}),
                              dir / "resumed.json", dir / "resumed_err.txt");
  EXPECT_EQ(wait_exit(resumed), 0) << read_text(dir / "resumed_err.txt");
  EXPECT_NE(read_text(dir / "resumed_err.txt").find("resuming from " + std::to_string(recorded) + " recorded evaluations of 1 solves"),
            std::string::npos)
      << read_text(dir / "resumed_err.txt");
  ASSERT_EQ(wait_exit(whole), 0) << read_text(dir / "whole_err.txt");
  const auto a = nlohmann::json::parse(read_text(dir / "whole.json")).at("gears").at(0);
  const auto b = nlohmann::json::parse(read_text(dir / "resumed.json")).at("gears").at(0);
  EXPECT_EQ(a.at("design"), b.at("design"));
  EXPECT_EQ(a.at("objective_s"), b.at("objective_s"));
  EXPECT_EQ(a.at("evaluations"), b.at("evaluations"));
  EXPECT_FALSE(nlohmann::json::parse(read_text(out / "optimise.json")).contains("partial"));
  EXPECT_FALSE(fs::exists(out / "resume.fingerprint")); // a finished set holds no records
  const CliResult again = run_cli("optimise --gear 4 --out '" + out.string() + "' --resume", dir);
  EXPECT_EQ(again.exit_code, 2) << again.err;
  EXPECT_NE(again.err.find("holds no interrupted optimise"), std::string::npos) << again.err;
  fs::remove_all(dir);
}

// optimise --transmission as optimise: Ctrl-C keeps the finished solves (each side alone, the
// joint ones) marked partial with every solve's evaluations, and --resume answers the recorded
// points from them and ends where an uninterrupted run ends.
TEST(Cancellation, TransmissionOptimiseKeepsFinishedSolvesAndResumes) {
  const fs::path dir = scratch_dir("optimise_transmission_interrupt");
  const std::string cases = SYNCOPT_CASES_DIR;
  const std::vector<std::string> options = {"--case", cases + "/dct6.toml", "optimise", "--transmission", "--cycle",
                                            cases + "/cycles/example_cycle.csv", "--objective", "design", "--alignments", "1",
                                            "--max-evaluations", "40", "--threads", "1", "--json"};
  auto with = [&](const std::vector<std::string>& more) { return joined(options, more); };
  const pid_t whole = start(with({}), dir / "whole.json", dir / "whole_err.txt");
  const fs::path out = dir / "o";
  const pid_t child = start(with({"--out", out.string()}), dir / "partial.json", dir / "err.txt");
  ASSERT_TRUE(wait_for(dir / "err.txt", "1 of 8 solves")) << read_text(dir / "err.txt"); // a side alone has finished
  ::kill(child, SIGINT);
  EXPECT_EQ(wait_exit(child), 130);
  const std::string err = read_text(dir / "err.txt");
  EXPECT_NE(err.find("optimise --transmission interrupted: "), std::string::npos) << err;
  EXPECT_NE(err.find("the same command with --resume goes on from them"), std::string::npos) << err;
  const auto partial = nlohmann::json::parse(read_text(out / "transmission_optimum.json"));
  EXPECT_TRUE(partial.at("partial").get<bool>());
  EXPECT_FALSE(partial.at("unfinished").empty());
  EXPECT_TRUE(fs::exists(out / "resume.fingerprint"));
  ASSERT_TRUE(fs::exists(out / "resume_gear1_nlopt_alone.evaluations")) << "the first side alone was under way or done";

  const pid_t resumed = start(with({"--out", out.string(), "--resume"}), dir / "resumed.json", dir / "resumed_err.txt");
  EXPECT_EQ(wait_exit(resumed), 0) << read_text(dir / "resumed_err.txt");
  EXPECT_NE(read_text(dir / "resumed_err.txt").find("optimise --transmission: resuming from "), std::string::npos)
      << read_text(dir / "resumed_err.txt");
  ASSERT_EQ(wait_exit(whole), 0) << read_text(dir / "whole_err.txt");
  const auto a = nlohmann::json::parse(read_text(dir / "whole.json"));
  const auto b = nlohmann::json::parse(read_text(dir / "resumed.json"));
  EXPECT_FALSE(b.at("partial").get<bool>());
  EXPECT_EQ(a.at("sides"), b.at("sides"));
  ASSERT_EQ(a.at("solves").size(), b.at("solves").size());
  for (std::size_t i = 0; i < a.at("solves").size(); ++i)
    for (const char* key : {"backend", "objective_ms", "feasible", "evaluations", "failing"})
      EXPECT_EQ(a.at("solves")[i].at(key), b.at("solves")[i].at(key)) << key; // the engagement counters count this run's evaluations
  EXPECT_FALSE(fs::exists(out / "resume.fingerprint")); // a finished set holds no records
  fs::remove_all(dir);
}

TEST(Cancellation, ParetoKeepsTheSolvedPointsMarkedPartial) {
  const fs::path dir = scratch_dir("pareto_interrupt");
  const pid_t child = start({"pareto", "--versus", "cone_diameter", "--points", "8", "--solver", "nlopt", "--threads", "1", "--json", "--out",
                             (dir / "p").string()},
                            dir / "out.json", dir / "err.txt");
  ASSERT_TRUE(wait_for(dir / "err.txt", "pareto: 1 of 9 solves")) << read_text(dir / "err.txt");
  ::kill(child, SIGINT);
  EXPECT_EQ(wait_exit(child), 130);
  const std::string err = read_text(dir / "err.txt");
  EXPECT_NE(err.find("pareto interrupted: "), std::string::npos) << err;
  const auto j = nlohmann::json::parse(read_text(dir / "p" / "pareto.json"));
  EXPECT_TRUE(j.at("partial").get<bool>());
  EXPECT_GE(j.at("solves").get<int>(), 1);
  EXPECT_LT(j.at("solves").get<int>(), 9);
  EXPECT_GE(j.at("front").size(), 1u);
  fs::remove_all(dir);
}
