// Never a wrong verdict, round two (issue 20): one regression test per defect of the review,
// each failing on the code before it (f6b4b4c), and the metamorphic properties the review asked
// for (the envelope's weights and points, resume at any cut).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <tuple>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/cases/case_writer.hpp"
#include "syncopt/constraints/assessment.hpp"
#include "syncopt/constraints/closed_form.hpp"
#include "syncopt/design/envelope.hpp"
#include "syncopt/design/evaluation.hpp"
#include "syncopt/design/pareto.hpp"
#include "syncopt/model/engagement.hpp"
#include "syncopt/model/envelope_weights.hpp"
#include "syncopt/study/runner.hpp"
#include "syncopt/tests/support/child_process.hpp"
#include "syncopt/tests/support/run_cli.hpp"

namespace syncopt::test {
namespace {

namespace fs = std::filesystem;

const std::string kDct6 = "--case '" + bundled_case("dct6.toml").string() + "' ";

model::Case dct6_gear(int gear, const std::vector<std::string>& overrides = {}) {
  return cases::load_case_file(bundled_case("dct6.toml"), overrides).gear(gear);
}

double mean_objective(const model::Case& c) {
  const design::DesignEvaluator evaluator(c, design::Objective::Mean);
  return evaluator.evaluate(c).objective_s;
}

// 1. Weights that zero every point are refused with the key; weights that would underflow as a
// product are normalised per axis, so scaling any axis changes nothing.
TEST(EnvelopeWeights, AProductOfZeroIsRefusedNamingTheAxis) {
  const fs::path dir = scratch_dir("weights_zero");
  for (const auto& [gear, set, key] : {std::tuple{1, "envelope.upshift_weight=1", "envelope.upshift_weight"},
                                       std::tuple{6, "envelope.upshift_weight=0", "envelope.upshift_weight"},
                                       std::tuple{1, "envelope.shifts=up", "envelope.shifts"}}) {
    const CliResult r = run_cli("optimise " + kDct6 + "--gear " + std::to_string(gear) + " --objective mean --set " + set, dir);
    EXPECT_EQ(r.exit_code, 2) << set << r.err;
    EXPECT_NE(r.err.find(std::string(key) + ": "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("gear " + std::to_string(gear)), std::string::npos) << r.err;
  }
  fs::remove_all(dir);
}

TEST(EnvelopeWeights, ScalingAnAxisLeavesWeightsAndMeanUnchanged) {
  const model::Case plain = dct6_gear(4);
  const model::Case tiny = dct6_gear(4, {"envelope.speed_weights=[5e-201, 3.5e-201, 1.5e-201]",
                                         "envelope.temp_weights=[6e-201, 3e-201, 1e-201]"});
  const auto a = design::envelope_points(plain), b = design::envelope_points(tiny);
  ASSERT_EQ(a.size(), b.size());
  double total = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(b[i].weight, a[i].weight, 1e-14) << i; // before: every weight 0, the mean 0 ms
    EXPECT_GT(b[i].weight, 0.0);
    total += b[i].weight;
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
  const double mean = mean_objective(plain);
  EXPECT_GT(mean, 0.05);
  EXPECT_NEAR(mean_objective(tiny), mean, 1e-12 * mean);
}

TEST(EnvelopeWeights, PermutedOrDuplicatedPointsLeaveTheMeanUnchanged) {
  const double mean = mean_objective(dct6_gear(4));
  // The speeds in another order, with their weights.
  const model::Case permuted = dct6_gear(4, {"envelope.engine_speeds_rpm=[5000.0, 1500.0, 3000.0]", "envelope.speed_weights=[0.15, 0.5, 0.35]"});
  EXPECT_NEAR(mean_objective(permuted), mean, 1e-12 * mean);
  // One speed written twice with its weight split between the copies.
  const model::Case duplicated =
      dct6_gear(4, {"envelope.engine_speeds_rpm=[1500.0, 3000.0, 5000.0, 1500.0]", "envelope.speed_weights=[0.25, 0.35, 0.15, 0.25]"});
  EXPECT_NEAR(mean_objective(duplicated), mean, 1e-12 * mean);
}

// The same case written three ways engages bit for bit alike: inherited from its base or
// written out whole, a number written 95 or 9.5e1, the sleeve force left to P_IN A_S or given.
TEST(CaseEquivalence, TheSameCaseWrittenDifferentlyGivesTheSameBits) {
  auto run = [](const model::Case& c) {
    const auto drag = model::make_shift_drag(c);
    return model::EngagementSimulator(c, *drag).simulate();
  };
  const model::Case inherited = cases::load_case_file(bundled_case("paper_4th_gear.toml")).gear(4);
  const model::EngagementResult a = run(inherited);
  const fs::path dir = scratch_dir("equivalence");
  write_text(dir / "whole.toml", cases::case_to_toml(inherited));
  const model::EngagementResult b = run(cases::load_case_file(dir / "whole.toml").gear(4));
  const model::EngagementResult c = run(cases::load_case_file(bundled_case("paper_4th_gear.toml"), {"cone.mean_diameter_mm=9.5e1"}).gear(4));
  const double force_n = inherited.actuator.hydraulic_force_limit_n();
  char force[64];
  std::snprintf(force, sizeof force, "actuator.max_sleeve_force_n=%.17g", force_n);
  const model::EngagementResult d = run(cases::load_case_file(bundled_case("paper_4th_gear.toml"), {force}).gear(4));
  for (const model::EngagementResult* r : {&b, &c, &d}) {
    EXPECT_EQ(r->outcome, a.outcome);
    EXPECT_EQ(r->total_time_s, a.total_time_s); // bit for bit
    EXPECT_EQ(r->sync_time_s, a.sync_time_s);
    EXPECT_EQ(r->friction_work_j, a.friction_work_j);
    EXPECT_EQ(r->phases.size(), a.phases.size());
  }
  fs::remove_all(dir);
}

// Blocks of any size, taken by any number of threads, write the same file.
TEST(StudyFile, BlockSizeAndThreadsLeaveTheFileUnchanged) {
  const model::Case nominal = cases::load_case_file(bundled_case("paper_4th_gear.toml")).gear(4);
  study::StudyPlan plan;
  plan.gear = 4;
  plan.samples = 37;
  plan.keys.push_back(study::parse_uncertain_key("cone.angle_deg=normal:0.1"));
  plan.keys.push_back(study::parse_uncertain_key("operating.engine_speed_rpm=uniform:1500:3000"));
  const study::Sampler sampler(plan, nominal);
  const fs::path dir = scratch_dir("study_blocks");
  std::string first;
  for (const auto& [block, threads] : {std::pair{64, 1}, std::pair{1, 2}, std::pair{7, 2}, std::pair{5, 1}}) {
    study::StudyOptions o;
    o.block_samples = static_cast<std::uint64_t>(block);
    o.threads = threads;
    const fs::path csv = dir / ("b" + std::to_string(block) + "_t" + std::to_string(threads) + ".csv");
    ASSERT_EQ(study::run_study(sampler, csv, o), 37u);
    if (first.empty()) first = read_text(csv);
    EXPECT_EQ(read_text(csv), first) << block << " " << threads;
  }
  fs::remove_all(dir);
}

// 5. The envelope grid has a cap, named with its product, checked when the case is read; a
// problem of a shared key is said once for all the gears it applies to.
TEST(EnvelopeWeights, AnOversizedEnvelopeIsRefusedWithItsProduct) {
  std::string speeds = "envelope.engine_speeds_rpm=[";
  for (int i = 0; i < 500; ++i) speeds += (i ? ", " : "") + std::to_string(1000 + 8 * i);
  speeds += "]";
  std::string weights = "envelope.speed_weights=[1";
  for (int i = 1; i < 500; ++i) weights += ", 1";
  weights += "]";
  try {
    (void)cases::load_case_file(bundled_case("dct6.toml"), {speeds, weights});
    FAIL() << "accepted";
  } catch (const cases::CaseError& e) {
    std::string what;
    for (const auto& d : e.diagnostics()) what += d.key + ": " + d.message + "\n";
    EXPECT_NE(what.find("500 speed(s)"), std::string::npos) << what;
    EXPECT_NE(what.find("accepted at most " + std::to_string(model::kMaxEnvelopePoints)), std::string::npos) << what;
  }
}

// 2. "No trade-off" is decided from the points, not from their count.
TEST(ParetoFront, TradeOffIsDecidedFromThePoints) {
  design::Front f;
  design::FrontPoint fast, small;
  fast.objective_s = 0.1086, fast.measure = 110;
  small.objective_s = 0.1536, small.measure = 73.8;
  f.points = {fast, small};
  EXPECT_TRUE(design::has_trade_off(f, 1e-3)); // two points, a real trade-off (the review's case)
  f.points = {fast};
  EXPECT_FALSE(design::has_trade_off(f, 1e-3));
  design::FrontPoint same = fast;
  same.objective_s *= 1 + 1e-5, same.measure *= 1 - 1e-5; // within the solvers' noise
  f.points = {fast, same};
  EXPECT_FALSE(design::has_trade_off(f, 1e-3));
}

TEST(ParetoTradeOff, TwoPointsOfARealTradeOffAreNotCalledNone) {
  const fs::path dir = scratch_dir("pareto_two");
  const CliResult r = run_cli("pareto " + kDct6 + "--gear 4 --versus cone_diameter --points 2", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find("no trade-off"), std::string::npos) << r.out; // before: said for any front of fewer than 3
  fs::remove_all(dir);
}

// 3. Resume reads the study's fingerprint first, then checks every row before running anything.
const std::string kSmallStudy = "study " + kDct6 + "--gear 4 --vary cone.angle_deg=normal:0.1 --samples 40 --threads 2 ";

TEST(StudyResume, AnotherStudyOrAnEditedRowIsRefusedBeforeAnyRun) {
  const fs::path dir = scratch_dir("resume_fingerprint");
  const std::string out = "--out '" + (dir / "s").string() + "' ";
  ASSERT_EQ(run_cli(kSmallStudy + out, dir).exit_code, 0);
  const std::string full = read_text(dir / "s" / "study.csv");
  const std::string cut = full.substr(0, full.size() / 2);
  struct Case {
    std::string extra, message;
  };
  for (const Case& k : {Case{"--set cone.friction_dynamic=0.09", "case_sha256"}, Case{"--seed 2", "seed 1 in the file's study, 2 in this command"},
                        Case{"--margins", "margins no"}}) {
    write_text(dir / "s" / "study.csv", cut);
    const CliResult r = run_cli(kSmallStudy + out + "--resume " + k.extra, dir);
    EXPECT_EQ(r.exit_code, 2) << k.extra << r.err;
    EXPECT_NE(r.err.find(k.message), std::string::npos) << r.err;
    EXPECT_EQ(read_text(dir / "s" / "study.csv"), cut) << "nothing ran";
  }
  // Another gear of the same case (the review: --gear 3 exited 0 over a mixed file).
  write_text(dir / "s" / "study.csv", cut);
  const CliResult gear = run_cli("study " + kDct6 + "--gear 3 --vary cone.angle_deg=normal:0.1 --samples 40 " + out + "--resume", dir);
  EXPECT_EQ(gear.exit_code, 2) << gear.err;
  EXPECT_NE(gear.err.find("gear 4 in the file's study, 3 in this command"), std::string::npos) << gear.err;
  // An edited middle row, then a corrupt one: found before the remainder runs.
  std::string edited = cut;
  const std::size_t row5 = [&] {
    std::size_t at = 0;
    for (int line = 0; line < 6; ++line) at = edited.find('\n', at) + 1;
    return at;
  }();
  const std::size_t comma = edited.find(',', row5);
  edited.insert(comma + 1, "1"); // the drawn cone angle of row 5 changed
  write_text(dir / "s" / "study.csv", edited);
  const CliResult e = run_cli(kSmallStudy + out + "--resume", dir);
  EXPECT_EQ(e.exit_code, 2) << e.err;
  EXPECT_NE(e.err.find("row 5 (line 7) is not what this study draws"), std::string::npos) << e.err;
  EXPECT_EQ(read_text(dir / "s" / "study.csv"), edited);
  std::string corrupt = cut;
  corrupt.replace(corrupt.find(",engaged,", row5), 9, ",??,");
  write_text(dir / "s" / "study.csv", corrupt);
  const CliResult c = run_cli(kSmallStudy + out + "--resume", dir);
  EXPECT_EQ(c.exit_code, 2) << c.err;
  EXPECT_NE(c.err.find("row 5 (line 7)"), std::string::npos) << c.err;
  // Issue 36 item 14: an outcome edited with its verdict left, and a time that is no number.
  for (const auto& [from, to, message] : {std::tuple<std::string, std::string, std::string>{",engaged,", ",block_out,", "says feasible although its outcome is block_out"},
                                          {",engaged,final_travel,", ",engaged,final_travel,zzz", "has 'zzz"}}) {
    std::string bad = cut;
    const std::size_t at = bad.find(from, row5);
    ASSERT_NE(at, std::string::npos) << from;
    if (to.find("zzz") != std::string::npos) { // the end time replaced by a word
      const std::size_t number = at + from.size();
      bad.replace(at, from.size() + (bad.find(',', number) - number), to);
    } else {
      bad.replace(at, from.size(), to);
    }
    write_text(dir / "s" / "study.csv", bad);
    const CliResult r = run_cli(kSmallStudy + out + "--resume", dir);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("row 5 (line 7) " + message), std::string::npos) << r.err;
  }
  // A directory without its fingerprint cannot be continued.
  write_text(dir / "s" / "study.csv", cut);
  fs::remove(dir / "s" / "study.fingerprint");
  const CliResult none = run_cli(kSmallStudy + out + "--resume", dir);
  EXPECT_EQ(none.exit_code, 2) << none.err;
  EXPECT_NE(none.err.find("study.fingerprint is missing"), std::string::npos) << none.err;
  fs::remove_all(dir);
}

// Resume equals an uninterrupted run for any cut point (whole rows or part of one).
TEST(StudyResume, AnyCutPointResumesToTheUninterruptedFile) {
  const fs::path dir = scratch_dir("resume_any_cut");
  ASSERT_EQ(run_cli(kSmallStudy + "--out '" + (dir / "whole").string() + "'", dir).exit_code, 0);
  const std::string full = read_text(dir / "whole" / "study.csv");
  const std::size_t header = full.find('\n') + 1;
  for (std::size_t cut : {header, header + 1, full.size() / 3, full.size() / 2 + 7, full.size() - 1}) {
    const fs::path d = dir / ("cut" + std::to_string(cut));
    fs::create_directories(d);
    write_text(d / "study.csv", full.substr(0, cut));
    fs::copy_file(dir / "whole" / "study.fingerprint", d / "study.fingerprint");
    const CliResult r = run_cli(kSmallStudy + "--out '" + d.string() + "' --resume", dir);
    ASSERT_EQ(r.exit_code, 0) << cut << r.err;
    EXPECT_EQ(read_text(d / "study.csv"), full) << cut;
  }
  fs::remove_all(dir);
}

// --resume on something that is not a study's rows says what it is.
TEST(StudyResume, AFifoOrADirectoryIsNamedAsSuch) {
  const fs::path dir = scratch_dir("resume_fifo");
  fs::create_directories(dir / "d" / "study.csv");
  const CliResult d = run_cli(kSmallStudy + "--out '" + (dir / "d").string() + "' --resume", dir);
  EXPECT_EQ(d.exit_code, 2);
  EXPECT_NE(d.err.find("study.csv is a directory"), std::string::npos) << d.err; // before: "does not exist"
  fs::create_directories(dir / "f");
  ASSERT_EQ(::mkfifo((dir / "f" / "study.csv").c_str(), 0600), 0);
  const CliResult f = run_cli(kSmallStudy + "--out '" + (dir / "f").string() + "' --resume", dir);
  EXPECT_EQ(f.exit_code, 2);
  EXPECT_NE(f.err.find("is not a regular file"), std::string::npos) << f.err;
  fs::remove_all(dir);
}

#ifdef SYNCOPT_MPIEXEC
// 4. Ranks given different studies end the job with exit 2; a TMPDIR Open MPI cannot use is
// exit 2 in our words.
TEST(StudyMpiFingerprint, RanksOfAnotherStudyAreRefused) {
  const fs::path dir = scratch_dir("mpi_mismatch");
  const std::string exe = std::string("'") + SYNCOPT_EXE + "' ";
  const std::string study = "study --vary cone.angle_deg=normal:0.1 --samples 50 --out '" + (dir / "s").string() + "' ";
  const std::string cmd = std::string("'") + SYNCOPT_MPIEXEC + "' --allow-run-as-root --oversubscribe -n 1 " + exe + study +
                          "--seed 1 : -n 1 " + exe + study + "--seed 2 >'" + (dir / "o.txt").string() + "' 2>'" +
                          (dir / "e.txt").string() + "'";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2) << read_text(dir / "e.txt"); // before: 0 over a mixed file
  EXPECT_NE(read_text(dir / "e.txt").find("rank 1 was given another study than rank 0 (seed 1 in rank 0, 2 in rank 1)"),
            std::string::npos)
      << read_text(dir / "e.txt");
  const CliResult tmp = run_cli(study.substr(0, study.find("--out")) + "--out '" + (dir / "t").string() + "'", dir);
  EXPECT_EQ(tmp.exit_code, 0) << tmp.err;
  const std::string bad = "TMPDIR='" + (dir / "none").string() + "' '" + SYNCOPT_EXE + "' " + study.substr(0, study.find("--out")) +
                          "--out '" + (dir / "u").string() + "' 2>'" + (dir / "e2.txt").string() + "'";
  const int s2 = std::system(bad.c_str());
  ASSERT_TRUE(WIFEXITED(s2));
  EXPECT_EQ(WEXITSTATUS(s2), 2); // before: 1, with only Open MPI's text
  EXPECT_NE(read_text(dir / "e2.txt").find("does not exist; Open MPI keeps its session files there"), std::string::npos)
      << read_text(dir / "e2.txt");
  // Under a file size limit too small for Open MPI's session files (issue 36 item 14: exit 1
  // with 16 lines of PMIx text after SIGXFSZ).
  const std::string small = "bash -c \"ulimit -f 1000; '" + std::string(SYNCOPT_EXE) + "' " + study.substr(0, study.find("--out")) + "--out '" +
                            (dir / "f").string() + "' 2>'" + (dir / "e3.txt").string() + "'\"";
  const int s3 = std::system(small.c_str());
  ASSERT_TRUE(WIFEXITED(s3));
  EXPECT_EQ(WEXITSTATUS(s3), 2) << read_text(dir / "e3.txt");
  EXPECT_NE(read_text(dir / "e3.txt").find("study: the file size limit (ulimit -f 1000, in KiB) is below the 8192 KiB Open MPI's session files need"),
            std::string::npos)
      << read_text(dir / "e3.txt");
  EXPECT_EQ(read_text(dir / "e3.txt").find("PMIX"), std::string::npos) << read_text(dir / "e3.txt");
  EXPECT_FALSE(fs::exists(dir / "f"));
  fs::remove_all(dir);
}
#endif

// 12. A standard deviation beyond the key's range is refused, not collapsed onto the mean.
TEST(StudyRows, AHugeStandardDeviationIsRefused) {
  const fs::path dir = scratch_dir("huge_sd");
  const CliResult r = run_cli("study --vary cone.angle_deg=normal:1e18 --samples 10 --out '" + (dir / "s").string() + "'", dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("exceeds the width 44 of the key's accepted range"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "s"));
  fs::remove_all(dir);
}

// 11. Ctrl-C during a study says what was kept and how to go on.
TEST(StudyRows, InterruptionSaysTheRowsAreKept) {
  const fs::path dir = scratch_dir("study_interrupt");
  const fs::path out = dir / "s";
  ChildRun run{{"study", "--vary", "cone.angle_deg=normal:0.1", "--samples", "200000", "--threads", "1", "--out", out.string()}};
  run.stderr_file = dir / "err.txt";
  const pid_t child = start_syncopt(run);
  // Once a row is written (the file has a second line), not after a guessed time.
  auto has_a_row = [&] {
    const std::string text = read_text(out / "study.csv");
    return std::count(text.begin(), text.end(), '\n') >= 2;
  };
  for (int i = 0; i < 2000 && !has_a_row(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ::kill(child, SIGINT);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const std::string err = read_text(dir / "err.txt");
  EXPECT_NE(err.find("the finished rows are kept in"), std::string::npos) << err;
  EXPECT_EQ(err.find("nothing was written"), std::string::npos) << err;
  EXPECT_TRUE(fs::exists(out / "study.fingerprint"));
  fs::remove_all(dir);
}

#ifdef SYNCOPT_MPIEXEC
// 4. An interrupted study (an MPI build, not under mpirun) leaves no Open MPI session files.
TEST(StudyRows, InterruptionLeavesNoOpenMpiSessionFiles) {
  const fs::path dir = scratch_dir("study_mpi_files");
  const fs::path tmp = dir / "tmp", out = dir / "s";
  fs::create_directories(tmp);
  ChildRun run{{"study", "--vary", "cone.angle_deg=normal:0.1", "--samples", "200000", "--threads", "1", "--out", out.string()}};
  run.environment = {{"TMPDIR", tmp.string()}};
  const pid_t child = start_syncopt(run);
  for (int i = 0; i < 100 && !fs::exists(out / "study.csv"); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_FALSE(fs::is_empty(tmp)) << "Open MPI's session directory, while the study runs";
  ::kill(child, SIGTERM);
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 143);
  for (const auto& e : fs::directory_iterator(tmp)) ADD_FAILURE() << "left behind: " << e.path(); // before: ompi.<host>.<uid>/...
  fs::remove_all(dir);
}
#endif

// 14. check simulates the design shift over the alignments, and a map without a valid point fails.
TEST(CheckScope, EveryAlignmentOfThePitchIsSimulatedAndReported) {
  const fs::path dir = scratch_dir("check_alignments");
  const CliResult r = run_cli("check " + kDct6 + "--gear 6 --json", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto gear = nlohmann::json::parse(r.out)["gears"][0];
  const auto& a = gear["alignments"];
  EXPECT_EQ(a["pitch_samples"], 8);
  ASSERT_EQ(a["runs"].size(), 11u); // 8 over the pitch, tip on tip, both flanks beside the tip
  // Gear 6 passed every constraint at the ideal gap, yet one alignment of eight tip-stalls
  // (a study over random alignments saw it). Issue 22: that alignment lies in a band of 0.66 %
  // of the pitch, as narrow as gears 2-5 have between their samples; the verdict weighs the
  // band's share against constraints.max_failing_alignments_pct (default 1 %), and says so.
  int stalls = 0;
  for (const auto& run : a["runs"]) stalls += run["outcome"] == "tip_stall";
  EXPECT_GE(stalls, 1);
  EXPECT_FALSE(a["all_engaged"].get<bool>());
  ASSERT_EQ(a["failing_bands"].size(), 1u);
  EXPECT_EQ(a["failing_bands"][0]["outcome"], "tip_stall");
  EXPECT_NEAR(a["failing_fraction"].get<double>(), 0.0066, 0.0005);
  EXPECT_DOUBLE_EQ(a["allowed_failing_fraction"].get<double>(), 0.01);
  EXPECT_TRUE(a["acceptable"].get<bool>());
  EXPECT_TRUE(gear["feasible"].get<bool>());
  EXPECT_EQ(gear["design_shift_outcome"], "engaged");
  // Allowed half a per cent, the same band makes it infeasible, and the text says why.
  const CliResult text = run_cli("check " + kDct6 + "--gear 6 --set constraints.max_failing_alignments_pct=0.5", dir);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find(": INFEASIBLE"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("failing alignments: 0.66 % of the pitch (allowed 0.5 %, exceeded): tip_stall at psi_0"), std::string::npos)
      << text.out;
  fs::remove_all(dir);
}

TEST(Assessment, AMapWithoutAValidPointFailsEveryMapConstraint) {
  const model::Case c = dct6_gear(4);
  std::vector<model::DragMapPoint> map(3);
  for (auto& p : map) p.valid = false, p.peak_opposing_nm = 1e9, p.end_opposing_nm = 1e9;
  for (const auto& r : {constraints::sync_capacity(c, map), constraints::block_out(c, map), constraints::indexing(c, map)}) {
    EXPECT_FALSE(r.satisfied()) << r.name; // before: margin 100 %, a pass
    EXPECT_LT(r.margin, 0.0) << r.name;
    EXPECT_NE(r.detail.find("no point of the drag map"), std::string::npos) << r.detail;
  }
  for (const auto& r : {constraints::sync_capacity(c, {}), constraints::block_out(c, {})}) EXPECT_FALSE(r.satisfied()) << r.name;
}

// 15. One verdict per optimum: the headline is the re-check's, each stage named apart.
TEST(OptimiseHeadline, TheHeadlineFollowsTheRecheck) {
  const fs::path dir = scratch_dir("optimise_verdict");
  const CliResult r = run_cli("optimise " + kDct6 + "--gear 4 --solver nlopt --max-evaluations 30 --json", dir);
  ASSERT_LE(r.exit_code, 1) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out); // named: a range-for over a temporary's member would dangle
  for (const auto& g : j["gears"]) {
    for (const char* key : {"status", "solver_feasible", "recheck_feasible", "feasible"}) EXPECT_TRUE(g.contains(key)) << key;
    EXPECT_EQ(g["feasible"], g["recheck_feasible"]);
    EXPECT_EQ(r.exit_code, g["recheck_feasible"].get<bool>() ? 0 : 1);
  }
  fs::remove_all(dir);
}

// 8. A file a user put into a result directory is never deleted by the next run.
TEST(ResultDirectory, AForeignFileInAResultDirectoryIsRefused) {
  const fs::path dir = scratch_dir("foreign_file");
  const std::string out = "--out '" + (dir / "r").string() + "'";
  ASSERT_EQ(run_cli("dragmap --speeds 5 " + out, dir).exit_code, 0);
  ASSERT_EQ(run_cli("dragmap --speeds 5 " + out, dir).exit_code, 0) << "an earlier result set is replaced";
  write_text(dir / "r" / "my_notes.txt", "mine");
  const CliResult r = run_cli("dragmap --speeds 5 " + out, dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("'my_notes.txt' in it was not written by syncopt"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(dir / "r" / "my_notes.txt"), "mine");
  // A symbolic link to a directory is named as one.
  fs::create_directory_symlink(dir / "r", dir / "link");
  const CliResult link = run_cli("dragmap --speeds 5 --out '" + (dir / "link").string() + "'", dir);
  EXPECT_EQ(link.exit_code, 2);
  EXPECT_NE(link.err.find("is a symbolic link"), std::string::npos) << link.err;
  fs::remove_all(dir);
}

// 13. Past a file size limit the write is an error (exit 2), not SIGXFSZ, and no plot
// temporaries are left; those of a dead process are removed by the next run.
TEST(ResultDirectory, AFileSizeLimitIsAWriteError) {
  const fs::path dir = scratch_dir("ulimit_f");
  const fs::path tmp = dir / "tmp";
  fs::create_directories(tmp / "syncopt_plot_999999999_abcdef"); // no such process
  const std::string cmd = "ulimit -f 64; TMPDIR='" + tmp.string() + "' '" + SYNCOPT_EXE + "' simulate --out '" + (dir / "r").string() +
                          "' >'" + (dir / "o.txt").string() + "' 2>'" + (dir / "e.txt").string() + "'";
  const int status = std::system(("bash -c \"" + cmd + "\"").c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2) << read_text(dir / "e.txt"); // before: 153, killed by SIGXFSZ
  EXPECT_FALSE(fs::exists(dir / "r"));
  for (const auto& e : fs::directory_iterator(tmp)) ADD_FAILURE() << "left behind: " << e.path();
  fs::remove_all(dir);
}

// 7. A thread the system refuses is no abort: the work goes on with fewer.
TEST(ThreadRefusal, ARefusedThreadIsNoAbort) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer reserves terabytes of shadow memory: it cannot start under ulimit -v";
#endif
  const fs::path dir = scratch_dir("threads_refused");
  // Each thread reserves an 8 MiB stack: 200 of them do not fit into 1.2 GB with the program.
  const std::string cmd = "ulimit -v 1200000; '" + std::string(SYNCOPT_EXE) + "' sweep --param cone.angle_deg --from 6 --to 8 --steps 300 "
                          "--threads 200 >'" + (dir / "o.txt").string() + "' 2>'" + (dir / "e.txt").string() + "'";
  const int status = std::system(("bash -c \"" + cmd + "\"").c_str());
  ASSERT_TRUE(WIFEXITED(status)) << read_text(dir / "e.txt"); // before: SIGABRT (terminate called)
  EXPECT_EQ(WEXITSTATUS(status), 0) << read_text(dir / "e.txt");
  EXPECT_EQ(read_text(dir / "e.txt").find("terminate called"), std::string::npos);
  EXPECT_NE(read_text(dir / "e.txt").find("worker threads"), std::string::npos) << "the note says fewer threads ran";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace syncopt::test
