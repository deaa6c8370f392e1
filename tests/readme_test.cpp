// The README's "Your first design check in five minutes" as a new user follows it (issue 23):
// every fenced `sh` block is run, in order, from a directory laid out like the repository (its
// cases/ and build/release/apps/syncopt), and the `text` block after it is what it must print.

#include <gtest/gtest.h>

#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "syncopt/tests/support/run_cli.hpp"

namespace syncopt {
namespace {

namespace fs = std::filesystem;

struct Step {
  std::string commands, expected;
};

// The section `title` of `markdown`: from its heading to the next heading of its level.
std::string section(const std::string& markdown, const std::string& title) {
  const std::size_t start = markdown.find("\n## " + title + "\n");
  if (start == std::string::npos) return "";
  const std::size_t end = markdown.find("\n## ", start + 4);
  return markdown.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

// Each ```sh block with the ```text block that follows it (empty when another comes first).
std::vector<Step> steps_of(const std::string& text) {
  std::vector<Step> steps;
  std::size_t at = 0;
  while ((at = text.find("```", at)) != std::string::npos) {
    const std::size_t info_end = text.find('\n', at);
    const std::string info = text.substr(at + 3, info_end - at - 3);
    const std::size_t close = text.find("\n```", info_end);
    if (close == std::string::npos) break;
    const std::string body = text.substr(info_end + 1, close - info_end);
    if (info == "sh") steps.push_back({body, ""});
    else if (info == "text" && !steps.empty() && steps.back().expected.empty()) steps.back().expected = body;
    at = close + 4;
  }
  return steps;
}

std::string without_trailing_spaces(const std::string& text) {
  std::string out;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    line.erase(line.find_last_not_of(' ') + 1);
    out += line + "\n";
    start = end + 1;
  }
  while (out.size() >= 2 && out[out.size() - 1] == '\n' && out[out.size() - 2] == '\n') out.pop_back();
  return out;
}

// A directory laid out like the repository for the README's commands: its cases/, tests/data/
// and build/release/apps/syncopt.
fs::path repository_like(const std::string& name) {
  const fs::path repo = fs::path(SYNCOPT_CASES_DIR).parent_path();
  const fs::path dir = test::scratch_dir(name);
  fs::create_directory_symlink(repo / "cases", dir / "cases");
  fs::create_directories(dir / "tests");
  fs::create_directory_symlink(repo / "tests" / "data", dir / "tests" / "data");
  fs::create_directories(dir / "build" / "release" / "apps");
  fs::create_symlink(SYNCOPT_EXE, dir / "build" / "release" / "apps" / "syncopt");
  return dir;
}

// `case apply` notes the day it wrote a line ("case apply 2026-12-25: was ..."): the README shows
// the day its example was run, so the output's day (today, UTC) is read as that one.
std::string as_of_readme(std::string out, const std::string& expected) {
  const std::string tag = "case apply ";
  const std::size_t at = expected.find(tag);
  if (at == std::string::npos || at + tag.size() + 10 > expected.size()) return out;
  const std::string day = expected.substr(at + tag.size(), 10);
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char today[16];
  std::strftime(today, sizeof today, "%Y-%m-%d", &tm);
  for (std::size_t p = out.find(today); p != std::string::npos; p = out.find(today, p + 10)) out.replace(p, 10, day);
  return out;
}

// Runs each step in `dir`, in order; returns how many had a `text` block, each compared exactly.
int run_steps(const std::vector<Step>& steps, const fs::path& dir) {
  int compared = 0;
  for (const Step& step : steps) {
    const std::string script = (dir / "step.sh").string();
    test::write_text(script, step.commands);
    const std::string command = "cd '" + dir.string() + "' && sh '" + script + "' > out.txt 2> err.txt";
    const int status = std::system(command.c_str());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) <= 1) << step.commands << test::read_text(dir / "err.txt");
    if (step.expected.empty()) continue;
    EXPECT_EQ(without_trailing_spaces(as_of_readme(test::read_text(dir / "out.txt"), step.expected)), without_trailing_spaces(step.expected))
        << step.commands;
    ++compared;
  }
  return compared;
}

std::string readme_text() { return test::read_text(fs::path(SYNCOPT_CASES_DIR).parent_path() / "README.md"); }

TEST(Readme, FirstDesignCheckRunsAndPrintsWhatTheReadmeShows) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "the check with its report takes minutes under ASan; the release suite runs it";
#endif
  const std::string readme = readme_text();
  const std::string first = section(readme, "Your first design check in five minutes");
  ASSERT_FALSE(first.empty()) << "README.md has no 'Your first design check in five minutes' section";
  const std::vector<Step> steps = steps_of(first);
  ASSERT_GE(steps.size(), 4u);
  EXPECT_LT(readme.find("## Your first design check"), readme.find("## Commands")) << "the first check comes before the reference";
  const fs::path dir = repository_like("readme_first_check");
  EXPECT_GE(run_steps(steps, dir), 3);
  // The report the section tells the reader to open is there.
  EXPECT_TRUE(fs::exists(dir / "my_check" / "report.html"));
  fs::remove_all(dir);
}

TEST(Readme, SpeedSectionsMethodExamplePrintsWhatItShows) {
  const std::vector<Step> steps = steps_of(section(readme_text(), "Speed"));
  ASSERT_GE(steps.size(), 1u) << "README.md's Speed section shows solver.method with its output";
  const fs::path dir = repository_like("readme_speed");
  EXPECT_EQ(run_steps(steps, dir), static_cast<int>(steps.size()));
  fs::remove_all(dir);
}

TEST(Readme, CalibrationSectionsExamplePrintsWhatItShows) {
  const std::vector<Step> steps = steps_of(section(readme_text(), "Calibration: the model against your rig"));
  ASSERT_EQ(steps.size(), 3u) << "README.md's Calibration section: validate, calibrate, validate the calibrated case";
  const fs::path dir = repository_like("readme_calibration");
  EXPECT_EQ(run_steps(steps, dir), 3);
  EXPECT_TRUE(fs::exists(dir / "calibrated" / "calibrated.toml"));
  fs::remove_all(dir);
}

TEST(Readme, DutyCycleSectionsExamplePrintsWhatItShows) {
  const std::vector<Step> steps = steps_of(section(readme_text(), "Duty cycle: how often each synchroniser engages"));
  ASSERT_EQ(steps.size(), 2u) << "README.md's Duty cycle section: duty on the example cycle, then on its counts";
  const fs::path dir = repository_like("readme_duty");
  EXPECT_EQ(run_steps(steps, dir), 2);
  fs::remove_all(dir);
}

TEST(Readme, LiningLifeSectionsExamplePrintsWhatItShows) {
  const std::vector<Step> steps = steps_of(section(readme_text(), "Lining life: km to wear-out"));
  ASSERT_EQ(steps.size(), 1u) << "README.md's lining life section: life on the lined dct6 over the example cycle";
  const fs::path dir = repository_like("readme_life");
  EXPECT_EQ(run_steps(steps, dir), 1);
  fs::remove_all(dir);
}

TEST(Readme, TransmissionSectionsExamplesPrintWhatTheyShow) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "the joint optimisation takes minutes under ASan; the release suite runs it";
#endif
  const std::vector<Step> steps = steps_of(section(readme_text(), "The transmission over a drive cycle"));
  ASSERT_EQ(steps.size(), 2u) << "README.md's transmission section: check --transmission and optimise --transmission on the example cycle";
  const fs::path dir = repository_like("readme_transmission");
  EXPECT_EQ(run_steps(steps, dir), 2);
  fs::remove_all(dir);
}

} // namespace
} // namespace syncopt
