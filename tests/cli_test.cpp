// The command line as scripts see it: exit codes, messages naming file:line:column, key,
// value and accepted range, and nothing written on bad input.

#include <gtest/gtest.h>

#include <algorithm>
#include <iomanip>
#include <sstream>

#include <nlohmann/json.hpp>

#include "syncopt/apps/cli_common.hpp"
#include "syncopt/commands/run_control.hpp"
#include "syncopt/common/input_error.hpp"
#include "syncopt/tests/support/run_cli.hpp"

namespace syncopt::test {
namespace {

std::string default_text() { return single_gear_case_text(); }

// "bad.toml:LINE:COL" of the line holding `needle` in the default text.
std::string at(const std::string& needle, int column) {
  return "bad.toml:" + std::to_string(line_of(default_text(), needle)) + ":" + std::to_string(column);
}

// Replaces the first occurrence of `from` in the default case; fails the test if absent.
std::string edited(const std::string& from, const std::string& to) {
  std::string text = default_text();
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

struct BadInput {
  std::string name;
  std::string file_text;   ///< written to bad.toml and passed as --case (empty: no --case)
  std::string extra_args;  ///< after `case check`
  std::vector<std::string> expected; ///< substrings of stderr, each required
};

void PrintTo(const BadInput& b, std::ostream* os) { *os << b.name; }

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, ExitsTwoNamingTheProblem) {
  const BadInput& p = GetParam();
  const auto dir = scratch_dir("bad_" + p.name);
  std::string args = "case check";
  if (!p.file_text.empty()) {
    write_text(dir / "bad.toml", p.file_text);
    args += " '" + (dir / "bad.toml").string() + "'";
  }
  args += " " + p.extra_args + " --out '" + (dir / "out").string() + "'";
  const CliResult r = run_cli(args, dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  for (const std::string& e : p.expected) EXPECT_NE(r.err.find(e), std::string::npos) << "missing: " << e << "\nstderr:\n" << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "out")) << "bad input must write nothing";
  std::filesystem::remove_all(dir);
}

std::vector<BadInput> bad_inputs() {
  const std::string text = default_text();
  // `edited` keeps line counts, so at() names the edited line.
  return {
      {"truncated", text.substr(0, text.find("angle_deg = 7.0") + 11), "", {"bad.toml:", "TOML syntax error"}},
      {"non_utf8", edited("# paper Table 1", "# paper \xff Table 1"), "", {"bad.toml:", "TOML syntax error"}},
      {"duplicate_key", edited("\ncount = 1\n", "\ncount = 1\nangle_deg = 8.0\n"), "", {"bad.toml:", "TOML syntax error", "angle_deg"}},
      {"string_for_number", edited("angle_deg = 7.0", "angle_deg = \"seven\""), "",
       {at("angle_deg = 7.0", 13) + ": cone.angle_deg: expected a number in [1, 45] deg, got a string \"seven\""}},
      {"nan", edited("angle_deg = 7.0", "angle_deg = nan"), "", {at("angle_deg = 7.0", 13) + ": cone.angle_deg", "not a finite number"}},
      {"infinite", edited("mass_kg = 0.8", "mass_kg = inf"), "", {"sleeve.mass_kg", "not a finite number"}},
      {"angle_95_deg", edited("angle_deg = 7.0", "angle_deg = 95.0"), "",
       {at("angle_deg = 7.0", 13) + ": cone.angle_deg: value 95 deg is outside the accepted range [1, 45] deg"}},
      {"negative_inertia", edited("reflected_inertia_kgm2 = 0.0097", "reflected_inertia_kgm2 = -0.0097"), "",
       {"gear.reflected_inertia_kgm2: value -0.0097 kg m^2 is outside the accepted range (0, 100] kg m^2"}},
      {"near_miss_key", edited("angle_deg = 7.0", "angel_deg = 7.0"), "",
       {at("angle_deg = 7.0", 1) + ": cone.angel_deg: unknown key; did you mean 'cone.angle_deg'?", "cone.angle_deg: missing required key"}},
      {"unknown_section", edited("[detent]", "[detnet]"), "", {"detnet: unknown section; did you mean 'detent'?"}},
      {"missing_key", edited("friction_static = 0.11", "# removed"), "", {"cone.friction_static: missing required key"}},
      {"static_below_dynamic", edited("friction_static = 0.11", "friction_static = 0.05"), "",
       {"cone.friction_static: static friction 0.05 is below the dynamic friction 0.1"}},
      {"friction_one", edited("\nfriction = 0.1\n", "\nfriction = 1.0\n"), "", {"chamfer.friction: value 1 is outside the accepted range [0, 1)"}},
      {"float_for_integer", edited("\ncount = 1\n", "\ncount = 1.5\n"), "", {"cone.count: expected an integer in [1, 3], got a float 1.5"}},
      {"unknown_choice", edited("model = \"full\"", "model = \"viscous\""), "", {"drag.model: \"viscous\" is not accepted; expected one of \"full\", \"constant\""}},
      {"max_force_inconsistent", edited("dead_volume_cm3 = 5.0", "max_sleeve_force_n = 500.0\ndead_volume_cm3 = 5.0"), "",
       {"actuator.max_sleeve_force_n: given 500 N, but supply pressure x piston area is 353"}},
      {"every_problem_at_once", edited("mass_kg = 0.06", "mass_kg = -1.0").replace(text.find("teeth = 36"), 10, "teeth = 2 "), "",
       {"ring.mass_kg: value -1 kg", "chamfer.teeth: value 2 is outside the accepted range [3, 500]", "2 problem(s)"}},
      {"missing_file", "", "'/nonexistent/case.toml'", {"/nonexistent/case.toml: cannot read the case file"}},
      {"set_bad_path", "", "--set cone.angel_deg=7", {"--set #1 'cone.angel_deg=7': cone.angel_deg: unknown key; did you mean 'cone.angle_deg'?"}},
      {"set_bad_value", "", "--set cone.angle_deg=abc", {"--set #1 'cone.angle_deg=abc': cone.angle_deg: expected a number in [1, 45] deg, got a string \"abc\""}},
      {"set_out_of_range", "", "--set chamfer.angle_deg=95", {"chamfer.angle_deg: value 95 deg is outside the accepted range [10, 85] deg"}},
      {"set_without_equals", "", "--set cone.angle_deg", {"--set #1 'cone.angle_deg': expected key.path=value"}},
      {"set_unknown_gear", "", "--set gears.3.cone.angle_deg=8", {"the case has no gear 3"}},
  };
}

INSTANTIATE_TEST_SUITE_P(CaseCheck, BadInputTest, ::testing::ValuesIn(bad_inputs()),
                         [](const auto& info) { return info.param.name; });

// Bad input is exit 2 in the command line's words (an option by its flag); a library
// std::invalid_argument that is not an input error is a bug: exit 3, "internal error".
TEST(ExitCodes, InputIsTwoInTheFlagsWordsAndAStrayInvalidArgumentIsABug) {
  auto exit_of = [](auto error, std::string* said) {
    std::ostringstream err;
    const int code = apps::failure_exit(std::make_exception_ptr(error), err);
    *said = err.str();
    return code;
  };
  std::string said;
  EXPECT_EQ(exit_of(commands::OptionsError("oil_temps_c", "151 is outside [-50, 150] degC"), &said), 2);
  EXPECT_EQ(said, "syncopt: error: --oil-temp: 151 is outside [-50, 150] degC\n");
  EXPECT_EQ(exit_of(common::InputError("vary", "HIGH must exceed LOW", "k=uniform:2:1"), &said), 2);
  EXPECT_EQ(said, "syncopt: error: --vary k=uniform:2:1: HIGH must exceed LOW\n");
  EXPECT_EQ(exit_of(common::InputError("", "the traces give 3 values for 4 fitted ones"), &said), 2);
  EXPECT_EQ(said, "syncopt: error: the traces give 3 values for 4 fitted ones\n");
  EXPECT_EQ(exit_of(std::invalid_argument("Integrator: 1 to 16 states"), &said), 3);
  EXPECT_NE(said.find("syncopt: internal error: Integrator: 1 to 16 states"), std::string::npos) << said;
  EXPECT_NE(said.find("please report"), std::string::npos) << said;
  EXPECT_EQ(exit_of(std::bad_alloc(), &said), 2);
  EXPECT_EQ(exit_of(std::logic_error("unreachable"), &said), 3);
  EXPECT_EQ(exit_of(cases::CaseError({{"a.toml:3", "cone.angle_deg", "70 is outside [5, 12] deg"}}), &said), 2);
  EXPECT_NE(said.find("1 problem(s); nothing was run or written"), std::string::npos) << said;
}

TEST(Cli, BadSetWithoutSubcommandExitsTwo) {
  const auto dir = scratch_dir("nosub");
  const CliResult r = run_cli("--set cone.angle_deg=abc", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cone.angle_deg: expected a number"), std::string::npos) << r.err;
}

// Issue 26: one line for a result set, not a line per file; --verbose lists them.
TEST(Cli, OutSaysHowManyFilesInOneLineAndVerboseListsThem) {
  const auto dir = scratch_dir("wrote");
  const CliResult quiet = run_cli("simulate --out '" + (dir / "a").string() + "'", dir);
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir / "a"))
    if (e.path().filename().string()[0] != '.') ++files;
  EXPECT_NE(quiet.err.find("wrote " + std::to_string(files) + " files to " + (dir / "a").string() + " (--verbose lists them)\n"), std::string::npos)
      << quiet.err;
  EXPECT_EQ(quiet.err.find("trace.csv"), std::string::npos) << quiet.err;
  const CliResult verbose = run_cli("simulate --verbose --out '" + (dir / "b").string() + "'", dir);
  ASSERT_EQ(verbose.exit_code, 0) << verbose.err;
  EXPECT_NE(verbose.err.find("  " + (dir / "b" / "trace.csv").string() + "\n"), std::string::npos) << verbose.err;
}

// Issue 26: a solve's last line names the objective's unit (it said "objective 0.265139").
TEST(Cli, OptimiseSaysTheObjectiveAsAnEngagementTimeInMs) {
  const auto dir = scratch_dir("optimise_line");
  const CliResult r = run_cli("optimise --gear 4 --solver nlopt --max-evaluations 20", dir);
  ASSERT_LE(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("optimise: gear 4 nlopt: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(", design engagement time "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(" ms, 20 evaluations, "), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("objective 0."), std::string::npos) << r.err;
}

TEST(Cli, UnknownOptionIsUsageErrorTwo) {
  const auto dir = scratch_dir("usage");
  const CliResult r = run_cli("case check --no-such-option", dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
}

TEST(Cli, HelpAndVersionExitZero) {
  const auto dir = scratch_dir("help");
  EXPECT_EQ(run_cli("--help", dir).exit_code, 0);
  const CliResult v = run_cli("--version", dir);
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_NE(v.out.find("syncopt "), std::string::npos);
}

TEST(Cli, CaseCheckJsonPrintsTheResolvedCase) {
  const auto dir = scratch_dir("json");
  const CliResult r = run_cli("case check '" + bundled_case("paper_4th_gear.toml").string() + "' --json", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["gears"].size(), 1u);
  EXPECT_DOUBLE_EQ(j["gears"][0]["cone"]["angle_deg"].get<double>(), 7.0);
  EXPECT_EQ(j["gears"][0]["gear"]["number"].get<int>(), 4);
  EXPECT_EQ(j["default_gear"].get<int>(), 4);
}

TEST(Cli, SetOverrideReachesTheResolvedCase) {
  const auto dir = scratch_dir("set");
  const CliResult r = run_cli("case check --json --set cone.angle_deg=8.5 --set cone.count=2", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_DOUBLE_EQ(j["gears"][0]["cone"]["angle_deg"].get<double>(), 8.5);
  EXPECT_EQ(j["gears"][0]["cone"]["count"].get<int>(), 2);
}

TEST(Cli, DragmapJsonListsEveryPointWithItsBreakdown) {
  const auto dir = scratch_dir("dragmap");
  const CliResult r = run_cli("dragmap --case '" + bundled_case("dct6.toml").string() + "' --gear 1 --oil-temp 40,-20 --speeds 3 --json", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["points"].size(), 6u); // 2-1 only x 3 speeds x 2 temperatures
  for (const auto& p : j["points"]) {
    for (const char* key : {"gear", "shift", "engine_speed_rpm", "oil_temp_c", "t_d_nm", "pi_d", "breakdown"})
      EXPECT_TRUE(p.contains(key)) << key;
    EXPECT_EQ(p["shift"], "down");
    EXPECT_TRUE(p["breakdown"].contains("clutch"));
  }
  // drag.md table 8.5: 2-1 at 6000 rpm, 40 degC, -11.2 N m at synchronism, where it peaks.
  EXPECT_NEAR(j["points"][2]["t_d_nm"].get<double>(), 11.2, 1.12);
}

TEST(Cli, CheckJsonAndStrictExitCode) {
  const auto dir = scratch_dir("check");
  const std::string dct = "--case '" + bundled_case("dct6.toml").string() + "'";
  const CliResult r = run_cli("check " + dct + " --gear 1 --json", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err; // infeasible, but not --strict
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["feasible"].get<bool>()); // the assumed 1st-gear chamfer blocks out at 2-1, 6000 rpm
  ASSERT_EQ(j["gears"].size(), 1u);
  const auto& g = j["gears"][0];
  for (const char* key : {"gear", "feasible", "engagement_time_s", "constraints"}) EXPECT_TRUE(g.contains(key)) << key;
  bool block_out_named = false;
  for (const auto& c : g["constraints"]) {
    for (const char* key : {"name", "satisfied", "margin", "value", "limit", "worst_point"}) EXPECT_TRUE(c.contains(key)) << key;
    if (c["name"] == "block_out") {
      block_out_named = true;
      EXPECT_FALSE(c["satisfied"].get<bool>());
      EXPECT_EQ(c["worst_point"]["previous_gear"], 2);
      EXPECT_NEAR(c["worst_point"]["engine_speed_rpm"].get<double>(), 6000, 1e-6);
    }
  }
  EXPECT_TRUE(block_out_named);
  EXPECT_EQ(run_cli("check " + dct + " --gear 1 --strict", dir).exit_code, 1);
  EXPECT_EQ(run_cli("check " + dct + " --gear 4 --strict", dir).exit_code, 0);
}

// A design shift that does not engage: no time in the table (its outcome's name ran into the
// verdict, "INFEASIBLEearly_unblocking"), the outcome on a line of its own.
TEST(Cli, CheckTableGivesAShiftThatDoesNotEngageItsOwnLine) {
  const auto dir = scratch_dir("check_not_engaged");
  const CliResult r = run_cli("check --case '" + bundled_case("dct6.toml").string() + "' --gear 4 --set gears.4.chamfer.angle_deg=40", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find("INFEASIBLEearly"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("   4  INFEASIBLE             -"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n  gear 4: the design shift does not engage (early_unblocking)\n"), std::string::npos) << r.out;
}

TEST(Cli, CheckReportHtmlIsWellFormedAndEmbedsItsFigures) {
  const auto dir = scratch_dir("report");
  const CliResult r = run_cli("check --gear 4 --out '" + (dir / "report").string() + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string html = read_text(dir / "report" / "report.html");
  const std::string md = read_text(dir / "report" / "report.md");
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("</html>"), std::string::npos);
  // Self-contained: inline SVG figures (drag map, two dimensionless maps, the trace), no links out.
  size_t svgs = 0;
  for (size_t pos = html.find("<svg"); pos != std::string::npos; pos = html.find("<svg", pos + 1)) ++svgs;
  EXPECT_GE(svgs, 4u);
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  EXPECT_EQ(html.find("href=\"http"), std::string::npos);
  // Balanced structure: every table, figure and svg that opens closes.
  for (const std::string tag : {"table", "figure", "svg", "tr"}) {
    size_t open = 0, close = 0;
    for (size_t p = html.find("<" + tag); p != std::string::npos; p = html.find("<" + tag, p + 1))
      if (html[p + 1 + tag.size()] == '>' || html[p + 1 + tag.size()] == ' ') ++open;
    for (size_t p = html.find("</" + tag + ">"); p != std::string::npos; p = html.find("</" + tag + ">", p + 1)) ++close;
    EXPECT_EQ(open, close) << tag;
  }
  EXPECT_NE(md.find("| cone_lock |"), std::string::npos);
}

TEST(Cli, TheReportsDesignWindowJudgesTheTemperaturesTheCheckJudged) {
  // Issue 36 item 1: with --oil-temp 40,-20 every gear fails at -20 degC, but the report's design
  // windows were computed over the case's own temperatures (40 degC) and showed 64.6 % of gear 4's
  // plane feasible, its design in the green. The window over the check's temperatures is empty.
  const auto dir = scratch_dir("cold_report");
  const CliResult r = run_cli("check --gear 4 --oil-temp 40,-20 --out '" + (dir / "report").string() + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("INFEASIBLE"), std::string::npos) << r.out;
  const std::string md = read_text(dir / "report" / "report.md");
  const auto window = md.find("design window in cone angle");
  ASSERT_NE(window, std::string::npos) << md.substr(0, 3000);
  const std::string caption = md.substr(window, md.find('\n', window) - window);
  EXPECT_NE(caption.find("(0.0 % of the plane)"), std::string::npos) << caption;
  EXPECT_NE(caption.find("Violated over the whole plane: sync_capacity"), std::string::npos) << caption;
  EXPECT_NE(caption.find("The case's design (7.00, 60.00), 118.8 ms, infeasible."), std::string::npos) << caption;
}

// Issue 36, "Done when": one check --out run walked output by output (the text, check.json,
// report.md, report.html and the numbers the figures state): for the scope, one verdict; for
// each margin, one number; one headline time and one mean time, the same everywhere.
TEST(Cli, OneCheckRunSaysOneVerdictOneNumberPerMarginAndOneTimeInEveryOutput) {
  const auto dir = scratch_dir("one_verdict");
  const CliResult r = run_cli("check --gear 4 --oil-temp 40,-20 --out '" + (dir / "r").string() + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(read_text(dir / "r" / "check.json"));
  const std::string md = read_text(dir / "r" / "report.md"), html = read_text(dir / "r" / "report.html");
  const nlohmann::json& g = j.at("gears").at(0);
  auto fixed = [](double v, int digits) {
    std::ostringstream os;
    os << std::fixed << std::setprecision(digits) << v;
    return os.str();
  };
  // The verdict, with its scope.
  const bool feasible = j.at("feasible").get<bool>();
  EXPECT_FALSE(feasible);
  EXPECT_EQ(r.out.rfind(std::string("check, case ") , 0), 0u);
  EXPECT_NE(r.out.find(feasible ? "every gear feasible" : ": INFEASIBLE"), std::string::npos) << r.out.substr(0, 200);
  EXPECT_NE(md.find(feasible ? "**Verdict: every gear is feasible**" : "**Verdict: INFEASIBLE**"), std::string::npos);
  EXPECT_NE(html.find(feasible ? "Verdict: every gear is feasible" : "Verdict: INFEASIBLE"), std::string::npos);
  const std::string scope = g.at("scope").get<std::string>();
  EXPECT_NE(scope.find("drag map: 80 points, 2 shifts at 40, -20 degC"), std::string::npos) << scope;
  EXPECT_NE(r.out.find("gear 4: " + scope), std::string::npos) << r.out;
  EXPECT_NE(md.find("Gear 4 INFEASIBLE over: " + scope), std::string::npos);
  // Each margin: the same number in the text's table and the report's table.
  const std::size_t text_row = r.out.find("\n   4  "), md_row = md.find("| [4](#gear-4) |");
  ASSERT_NE(text_row, std::string::npos);
  ASSERT_NE(md_row, std::string::npos);
  const std::string text_line = r.out.substr(text_row + 1, r.out.find('\n', text_row + 1) - text_row - 1);
  const std::string md_line = md.substr(md_row, md.find('\n', md_row) - md_row);
  for (const auto& c : g.at("constraints")) {
    const std::string margin = fixed(c.at("margin").get<double>() * 100, 1) + " %";
    EXPECT_NE(text_line.find(margin), std::string::npos) << c.at("name") << " " << margin << " in " << text_line;
    EXPECT_NE(md_line.find(margin), std::string::npos) << c.at("name") << " " << margin << " in " << md_line;
  }
  // The headline time (the case's alignment): table, report table, the window figure's caption.
  const std::string time = fixed(g.at("engagement_time_s").get<double>() * 1e3, 1);
  EXPECT_NE(text_line.find(" " + time + " "), std::string::npos) << text_line;
  EXPECT_NE(md_line.find("| " + time + " |"), std::string::npos) << md_line;
  EXPECT_NE(md.find("The case's design (7.00, 60.00), " + time + " ms"), std::string::npos);
  // The mean over the pitch: the text's alignment line and the report's sensitivity header.
  const std::string mean = fixed(g.at("mean_engagement_time_s").get<double>() * 1e3, 2);
  EXPECT_NE(r.out.find("(mean " + mean + " ms"), std::string::npos) << r.out;
  EXPECT_NE(md.find("mean engagement time over 8 tooth alignments of the pitch (" + mean + " ms)"), std::string::npos);
  // The design window judged the check's temperatures (item 1): the same verdict at the design.
  EXPECT_NE(md.find("The case's design (7.00, 60.00), " + time + " ms, infeasible."), std::string::npos);
}

TEST(Cli, WhatifReportsAColdBlockOut) {
  // A triple cone synchronises 4th gear at -20 degC, but its chamfer cannot turn the gear
  // against 40 N m of cold drag: block-out.
  const auto dir = scratch_dir("whatif");
  const CliResult r = run_cli("whatif --case '" + bundled_case("dct6.toml").string() +
                                  "' --gear 4 --set gears.4.cone.count=3 --oil-temp -20 --json", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& by_t = j["gears"][0]["by_temperature"];
  ASSERT_EQ(by_t.size(), 2u);
  EXPECT_TRUE(by_t[0]["feasible"].get<bool>()); // 40 degC
  EXPECT_EQ(by_t[1]["outcome"], "block_out");
  const auto& flipped = by_t[1]["flipped"];
  EXPECT_NE(std::find(flipped.begin(), flipped.end(), "block_out"), flipped.end());
  // No design in the bounds turns the gear against that drag (the search over every variable
  // together found none; issue 22): what must give is the drag, in N m at the worst point, the
  // excess of the drag over the block-out limit that check reports at -20 degC.
  for (const auto& f : by_t[1]["fixes"]) EXPECT_FALSE(f["feasible"].get<bool>()) << f.dump();
  EXPECT_TRUE(j["gears"][0]["fixes"].empty());
  const CliResult check = run_cli("check --case '" + bundled_case("dct6.toml").string() +
                                      "' --gear 4 --set gears.4.cone.count=3 --oil-temp -20 --json", dir);
  ASSERT_EQ(check.exit_code, 0) << check.err;
  double drag = 0, limit = 0;
  const nlohmann::json checked = nlohmann::json::parse(check.out); // named: a loop over a temporary's member dangles
  for (const auto& c : checked["gears"][0]["constraints"])
    if (c["name"] == "block_out") drag = c["value"].get<double>(), limit = c["limit"].get<double>();
  bool found = false;
  for (const auto& r : by_t[1]["drag_relief"])
    if (r["constraint"] == "block_out") {
      found = true;
      EXPECT_NEAR(r["reduction_nm"].get<double>(), drag - limit, 1e-9);
      EXPECT_NEAR(r["reduction_nm"].get<double>(), 32.2, 0.05);
      EXPECT_EQ(r["oil_temp_c"], -20);
    }
  EXPECT_TRUE(found) << by_t[1].dump();
}

TEST(Cli, MapsWritesBothDimensionlessMaps) {
  const auto dir = scratch_dir("maps");
  const CliResult r = run_cli("maps --json --out '" + (dir / "m").string() + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["design"]["pi_c"].get<double>(), 0.8206, 1e-4);
  for (const char* f : {"pi_c.csv", "pi_i.csv", "pi_c_map.svg", "pi_i_map.svg", "pi_c_map.png", "pi_i_map.png"})
    EXPECT_TRUE(std::filesystem::exists(dir / "m" / f)) << f;
  // Pi_I(60 deg, 0.1) at the design's ratio 1.26316 (the paper's 0.5416 at 1.2, times 1.26316 / 1.2)
  // is a row of the CSV, and the design's printed Pi_I.
  EXPECT_NE(read_text(dir / "m" / "pi_i.csv").find("60,0.1,0.570057"), std::string::npos);
  EXPECT_NEAR(j["design"]["pi_i"].get<double>(), 0.570057, 1e-6);
}

TEST(Cli, OutWritesLoadableFilesAndNoTemporaries) {
  const auto dir = scratch_dir("out");
  const CliResult r = run_cli("case check --out '" + (dir / "o").string() + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "o" / "case.json"));
  ASSERT_TRUE(std::filesystem::exists(dir / "o" / "gear4.toml"));
  for (const auto& entry : std::filesystem::directory_iterator(dir / "o"))
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
  const CliResult again = run_cli("case check '" + (dir / "o" / "gear4.toml").string() + "'", dir);
  EXPECT_EQ(again.exit_code, 0) << again.err;
}

} // namespace
} // namespace syncopt::test

namespace syncopt {
namespace {

// Issue 23: a misspelt command or a key typed without its unit gets a suggestion; each command's
// --help names the options every command takes (check's says what --out writes).
TEST(CliHelp, AMisspeltCommandAndAKeyWithoutItsUnitGetASuggestion) {
  const auto dir = test::scratch_dir("cli_help");
  const test::CliResult typo = test::run_cli("chekc --gear 4", dir);
  EXPECT_EQ(typo.exit_code, 2);
  EXPECT_NE(typo.err.find("'chekc' is not a command; did you mean 'check'?"), std::string::npos) << typo.err;
  EXPECT_NE(typo.err.find("'window'"), std::string::npos) << "the commands are listed";
  const test::CliResult key = test::run_cli("simulate --set cone.angle=7", dir);
  EXPECT_EQ(key.exit_code, 2);
  EXPECT_NE(key.err.find("cone.angle: unknown key; did you mean 'cone.angle_deg'?"), std::string::npos) << key.err;
  const test::CliResult help = test::run_cli("check --help", dir);
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--case FILE, --set KEY=VALUE"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("check --out DIR writes the feasibility report"), std::string::npos) << help.out;
  const test::CliResult extra = test::run_cli("check --gear 4 extra", dir);
  EXPECT_EQ(extra.exit_code, 2) << "an extra word after a command is still refused";
}

// Issue 40: CLI11's own refusals read as syncopt's ("syncopt: error: ..." naming the option) and
// say which command's --help lists the options; help and version are CLI11's.
TEST(Cli, TheParsersOwnErrorsReadAsSyncoptsAndNameTheCommand) {
  const auto dir = test::scratch_dir("cli11_words");
  for (const auto& [args, command] : std::vector<std::pair<std::string, std::string>>{
           {"optimise --bogus", "syncopt optimise"}, {"life --km abc", "syncopt life"}, {"case apply x --from ''", "syncopt case apply"},
           {"--threads 0 check", "syncopt check"}}) {
    const test::CliResult r = test::run_cli(args, dir);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(r.err.rfind("syncopt: error: ", 0), 0u) << args << ": " << r.err;
    EXPECT_NE(r.err.find(command + " --help lists its options"), std::string::npos) << args << ": " << r.err;
  }
  // --oil-temp on window, prices and assumptions, as on check: the run's constraints.oil_temps_c.
  const std::string dct6 = "--case '" + test::bundled_case("dct6.toml").string() + "' ";
  const test::CliResult cold = test::run_cli(dct6 + "--json window --gear 4 --no-search --fine 11 --coarse 3 --oil-temp 40,-20", dir);
  const test::CliResult set = test::run_cli(dct6 + "--set 'constraints.oil_temps_c=[40,-20]' --json window --gear 4 --no-search --fine 11 --coarse 3", dir);
  const test::CliResult warm = test::run_cli(dct6 + "--json window --gear 4 --no-search --fine 11 --coarse 3", dir);
  ASSERT_EQ(cold.exit_code, 0) << cold.err;
  auto without_provenance = [](const std::string& text) {
    nlohmann::json j = nlohmann::json::parse(text);
    j.erase("provenance");
    return j;
  };
  EXPECT_EQ(without_provenance(cold.out), without_provenance(set.out));
  EXPECT_NE(without_provenance(cold.out), without_provenance(warm.out)) << "the cold drag closes the window";
  for (const char* command : {"window", "prices", "assumptions"}) {
    const test::CliResult r = test::run_cli(dct6 + command + " --gear 4 --oil-temp 40,nan", dir);
    EXPECT_EQ(r.exit_code, 2) << command;
    EXPECT_NE(r.err.find("--oil-temp"), std::string::npos) << command << ": " << r.err;
  }
  const test::CliResult help = test::run_cli("case apply --help", dir);
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--from"), std::string::npos) << help.out;
}

} // namespace
} // namespace syncopt
