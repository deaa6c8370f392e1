#pragma once
// Runs the syncopt executable as a user would and captures what it prints.

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

namespace syncopt::test {

struct CliResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

/// A JSON result with its "provenance" (command line, date: what differs between two runs of
/// the same study) taken out, for comparing results byte for byte; the case hash must agree.
inline std::string without_provenance(const std::string& json_text, std::string* case_sha256 = nullptr) {
  auto j = nlohmann::json::parse(json_text);
  if (case_sha256) *case_sha256 = j.at("provenance").at("case_sha256").get<std::string>();
  j.erase("provenance");
  return j.dump(2);
}

/// A fresh directory under the system temp dir, unique per test.
inline std::filesystem::path scratch_dir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("syncopt_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// `args` is a shell-quoted argument string.
inline CliResult run_cli(const std::string& args, const std::filesystem::path& dir) {
  const auto out = dir / "stdout.txt";
  const auto err = dir / "stderr.txt";
  const std::string cmd = std::string("'") + SYNCOPT_EXE + "' " + args + " >'" + out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

inline std::filesystem::path bundled_case(const std::string& name) {
  return std::filesystem::path(SYNCOPT_CASES_DIR) / name;
}

/// A self-contained single-gear case (4th gear, 5-4, reflected inertia given): the shared
/// sections of cases/dct6.toml without its gear tables. Tests edit it line by line.
inline std::string single_gear_case_text() {
  std::string text = read_text(bundled_case("dct6.toml"));
  text = text.substr(0, text.find("# ---- the sleeves"));
  text.replace(text.find("[operating]\n"), 12, "[operating]\nprevious_gear = 5\n");
  text += "[gear]\nnumber = 4\nreflected_inertia_kgm2 = 0.0097\n";
  return text;
}

/// 1-based line of the first occurrence of `needle` in `text`.
inline int line_of(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  if (pos == std::string::npos) return -1;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(pos), '\n'));
}

} // namespace syncopt::test
