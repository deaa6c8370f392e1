// syncopt study over MPI (built with SYNCOPT_MPI=ON): two ranks under mpirun give the file of
// one process byte for byte, for one and two threads, and resume a cut file the same way.

#include <gtest/gtest.h>

#include "syncopt/tests/support/run_cli.hpp"

namespace syncopt::study {
namespace {

const std::string kStudy =
    "study --samples 150 --vary cone.friction_dynamic=normal:0.005 --vary operating.engine_speed_rpm=uniform:1500:5000 "
    "--vary cone.angle_deg=normal:0.3";

// `mpirun -n 2 syncopt ARGS`, as root too (CI's machine), more ranks than cores allowed.
test::CliResult mpirun(const std::string& args, const std::filesystem::path& dir) {
  const auto out = dir / "mpi_stdout.txt", err = dir / "mpi_stderr.txt";
  const std::string cmd = std::string("'") + SYNCOPT_MPIEXEC + "' --allow-run-as-root --oversubscribe -n 2 '" + SYNCOPT_EXE + "' " +
                          args + " >'" + out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  test::CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = test::read_text(out);
  r.err = test::read_text(err);
  return r;
}

TEST(StudyMpi, TwoRanksGiveTheFileOfOneProcess) {
  const auto dir = test::scratch_dir("study_mpi");
  const test::CliResult one = test::run_cli("--threads 1 --json --out '" + (dir / "one").string() + "' " + kStudy, dir);
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const std::string reference = test::read_text(dir / "one" / "study.csv");
  for (int threads : {1, 2}) {
    const std::string name = "ranks2_threads" + std::to_string(threads);
    const test::CliResult r = mpirun("--threads " + std::to_string(threads) + " --json --out '" + (dir / name).string() + "' " + kStudy, dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(test::read_text(dir / name / "study.csv"), reference) << name;
    auto j = nlohmann::json::parse(r.out), w = nlohmann::json::parse(one.out);
    EXPECT_EQ(j.at("ranks"), 2);
    for (auto* x : {&j, &w}) x->erase("provenance"), x->erase("csv"), x->erase("ranks"), x->erase("threads"), x->erase("timing");
    EXPECT_EQ(j.dump(), w.dump()) << name;
  }
}

TEST(StudyMpi, ResumeOnTwoRanksEqualsAnUninterruptedRun) {
  const auto dir = test::scratch_dir("study_mpi_resume");
  const test::CliResult whole = test::run_cli("--threads 1 --out '" + (dir / "whole").string() + "' " + kStudy, dir);
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  const std::string full = test::read_text(dir / "whole" / "study.csv");
  std::filesystem::create_directories(dir / "cut");
  test::write_text(dir / "cut" / "study.csv", full.substr(0, full.size() / 3));
  // The killed run had written its fingerprint before its first row.
  std::filesystem::copy_file(dir / "whole" / "study.fingerprint", dir / "cut" / "study.fingerprint");
  const test::CliResult r = mpirun("--threads 1 --out '" + (dir / "cut").string() + "' " + kStudy + " --resume", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(test::read_text(dir / "cut" / "study.csv"), full);
  // Rank 0 refusing the directory ends both ranks with exit 2, not a hang.
  const test::CliResult refused = mpirun("--out '" + (dir / "cut").string() + "' " + kStudy, dir);
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
}

} // namespace
} // namespace syncopt::study
