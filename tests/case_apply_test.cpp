// `case apply` (issue 40): changes written into a case file's own text keep every comment and
// line but the changed keys' (cases/case_edit), and the written file loads to exactly the case
// the changes give the original (commands/case_apply); a check's fix applied so checks as the fix
// said.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "syncopt/cases/case_edit.hpp"
#include "syncopt/cases/case_loader.hpp"
#include "syncopt/cases/case_writer.hpp"
#include "syncopt/commands/case_apply.hpp"
#include "syncopt/common/input_error.hpp"
#include "syncopt/common/text.hpp"
#include "syncopt/tests/support/run_cli.hpp"

namespace syncopt {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

const char* kSmall = "# a case\n"
                     "[cone]                 # shared\n"
                     "angle_deg = 7.0        # paper Table 1\n"
                     "mean_diameter_mm = 95.0\n"
                     "\n"
                     "[gears.4]              # the paper's\n"
                     "operating.previous_gear = 5\n"
                     "\n"
                     "# ---- the next gear\n"
                     "[gears.5]\n"
                     "cone.angle_deg = 6.5\n";

TEST(CaseEdit, AValueTheFileSetsChangesOnItsLineAndItsCommentKeepsItsColumn) {
  const cases::EditedText e = cases::edit_case_text(kSmall, "small.toml", {{"", "cone.angle_deg", "6.875", ""}});
  const std::vector<std::string> before = lines_of(kSmall), after = lines_of(e.text);
  ASSERT_EQ(after.size(), before.size());
  EXPECT_EQ(after[2], "angle_deg = 6.875      # paper Table 1") << "the '#' stays in column 24";
  EXPECT_EQ(after[2].find('#'), before[2].find('#'));
  EXPECT_EQ(after[10], "cone.angle_deg = 6.875") << "a value for every gear is written where a gear sets its own";
  for (std::size_t i = 0; i < before.size(); ++i)
    if (i != 2 && i != 10) {
      EXPECT_EQ(after[i], before[i]) << i;
    }
  EXPECT_EQ(cases::unified_diff(e, "a", "b"), "--- a\n+++ b\n@@ -3 +3 @@\n-angle_deg = 7.0        # paper Table 1\n+angle_deg = 6.875      # paper Table 1\n"
                                              "@@ -11 +11 @@\n-cone.angle_deg = 6.5\n+cone.angle_deg = 6.875\n");
}

TEST(CaseEdit, AnInheritedKeyEndsItsTableWithItsNoteBeforeTheBlankAndTheNextTablesComment) {
  const cases::EditedText e = cases::edit_case_text(kSmall, "small.toml", {{"gears.4", "cone.angle_deg", "6.9", "was 7 deg, from [cone]"},
                                                                           {"gears.4", "chamfer.angle_deg", "55", ""}});
  const std::vector<std::string> after = lines_of(e.text);
  ASSERT_EQ(after.size(), lines_of(kSmall).size() + 2);
  EXPECT_EQ(after[7], "cone.angle_deg = 6.9   # was 7 deg, from [cone]");
  EXPECT_EQ(after[8], "chamfer.angle_deg = 55");
  EXPECT_EQ(after[9], "");
  EXPECT_EQ(after[10], "# ---- the next gear");
  ASSERT_EQ(e.hunks.size(), 1u);
  EXPECT_EQ(cases::unified_diff(e, "a", "b"), "--- a\n+++ b\n@@ -7,0 +8,2 @@\n+cone.angle_deg = 6.9   # was 7 deg, from [cone]\n+chamfer.angle_deg = 55\n");
  // A section the file lacks is added at its end; a [gears.N.section] header takes the bare key.
  const cases::EditedText lining = cases::edit_case_text(kSmall, "small.toml", {{"", "lining.reserve_new_mm", "1.0", "assumed"}});
  EXPECT_EQ(lining.text, std::string(kSmall) + "\n[lining]\nreserve_new_mm = 1.0   # assumed\n");
  const std::string nested = "[gears.4]\nx = 1\n[gears.4.cone]\ncount = 2\n";
  EXPECT_EQ(cases::edit_case_text(nested, "n.toml", {{"gears.4", "cone.angle_deg", "7", ""}}).text, "[gears.4]\nx = 1\n[gears.4.cone]\ncount = 2\nangle_deg = 7\n");
}

TEST(CaseEdit, LineEndingsAMissingFinalNewlineAndAnArrayOverLinesAreKept) {
  const std::string crlf = "[cone]\r\nangle_deg = 7.0\r\n[envelope]\r\nengine_speeds_rpm = [1500.0,\r\n  3000.0]  # two\r\n[gears.4]\r\nx = 1";
  const cases::EditedText e = cases::edit_case_text(crlf, "crlf.toml", {{"", "envelope.engine_speeds_rpm", "[1000.0, 2000.0]", ""},
                                                                        {"gears.4", "cone.count", "2", ""}});
  EXPECT_EQ(e.text, "[cone]\r\nangle_deg = 7.0\r\n[envelope]\r\nengine_speeds_rpm = [1000.0, 2000.0]  # two\r\n[gears.4]\r\nx = 1\r\ncone.count = 2\r\n");
  EXPECT_EQ(cases::unified_diff(e, "a", "b"), "--- a\n+++ b\n@@ -4,2 +4 @@\n-engine_speeds_rpm = [1500.0,\n-  3000.0]  # two\n"
                                              "+engine_speeds_rpm = [1000.0, 2000.0]  # two\n@@ -7,0 +7 @@\n+cone.count = 2\n");
  EXPECT_THROW((void)cases::edit_case_text("[cone\n", "bad.toml", {{"", "cone.angle_deg", "7", ""}}), common::InputError);
  // A gear given only by dotted keys has no header to add a line under: refused, not guessed.
  EXPECT_THROW((void)cases::edit_case_text("gears.4.x = 1\n", "dotted.toml", {{"gears.4", "cone.count", "2", ""}}), common::InputError);
}

commands::CaseApplyOptions applying(const std::filesystem::path& file, std::vector<std::string> sets) {
  commands::CaseApplyOptions o;
  o.file = file;
  o.sets = std::move(sets);
  o.date = "2026-12-25";
  return o;
}

// The README's first design check with `case apply`: the flatter chamfer written into a copy of
// dct6, check's fix for it written too; every original comment and line is kept but the
// changed keys', and check on the written file gives the fix's verdict and margins.
TEST(CaseApply, ACheckFixAppliedToACopyOfDct6KeepsItsCommentsAndChecksAsTheFixSaid) {
  const std::filesystem::path dir = test::scratch_dir("case_apply");
  const std::filesystem::path copy = dir / "my_dct.toml";
  std::filesystem::copy_file(test::bundled_case("dct6.toml"), copy);
  const std::string original = test::read_text(copy);
  commands::CaseApplyOptions flatter = applying(copy, {"gears.4.chamfer.angle_deg=55"});
  flatter.in_place = true;
  const commands::CaseApplyResult first = commands::case_apply(flatter);
  ASSERT_TRUE(first.written);
  EXPECT_EQ(first.changes.at(0).origin, "[chamfer]");
  EXPECT_EQ(first.changes.at(0).was, "60 deg");
  const std::string flat_text = test::read_text(copy);
  EXPECT_NE(flat_text.find("[gears.4]                                 # the paper's Table 1 (shared sections)\noperating.previous_gear = 5\n"
                           "constraints.severe_engine_speed_rpm = 4000.0  # assumed kick-down 5-4 at 4000 rpm (5340 rpm after the shift)\n"
                           "chamfer.angle_deg = 55   # case apply 2026-12-25: was 60 deg, from [chamfer]\n"),
            std::string::npos);

  const test::CliResult check = test::run_cli("--case '" + copy.string() + "' check --gear 4 --json", dir);
  ASSERT_EQ(check.exit_code, 0) << check.err;
  ASSERT_FALSE(nlohmann::json::parse(check.out)["feasible"].get<bool>()) << "blocking fails at 55 deg";
  const nlohmann::json fix = nlohmann::json::parse(check.out)["gears"][0]["fixes"][0];
  ASSERT_TRUE(fix["feasible"].get<bool>());
  std::vector<std::string> sets;
  std::istringstream words(fix["set"].get<std::string>());
  for (std::string w; words >> w;)
    if (w != "--set") sets.push_back(w);
  ASSERT_EQ(sets.size(), 4u) << fix["set"];
  commands::CaseApplyOptions fixing = applying(copy, sets);
  fixing.out = dir / "fixed.toml";
  const commands::CaseApplyResult applied = commands::case_apply(fixing);
  ASSERT_TRUE(applied.written);
  const std::string fixed = test::read_text(dir / "fixed.toml");

  // Every line of the original is still there, in order, but the changed keys'.
  const std::vector<std::string> before = lines_of(original), after = lines_of(fixed);
  std::size_t j = 0, kept = 0, comments = 0;
  for (const std::string& line : before) {
    while (j < after.size() && after[j] != line) ++j;
    if (j < after.size()) ++kept, ++j;
    if (line.find('#') != std::string::npos) ++comments;
  }
  EXPECT_EQ(kept, before.size()) << "the fix's keys are all inherited: only lines added";
  EXPECT_GT(comments, 100u);
  EXPECT_EQ(after.size(), before.size() + 4) << "the flatter chamfer's line, then two keys added to [gears.4] and one to [synchronisers.S24]";
  EXPECT_NE(fixed.find("\nchamfer.angle_deg = 55.38 # case apply 2026-12-25: was 60 deg, from [chamfer]\n"), std::string::npos)
      << "the chamfer's own line, its value replaced:\n" << applied.diff;
  EXPECT_EQ(applied.edited.hunks.size(), 3u) << applied.diff;

  // The written file checks as the fix said: feasible, every margin the fix's re-check gave.
  const test::CliResult again = test::run_cli("--case '" + (dir / "fixed.toml").string() + "' check --gear 4 --json", dir);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  const nlohmann::json g = nlohmann::json::parse(again.out)["gears"][0];
  EXPECT_TRUE(g["feasible"].get<bool>());
  for (const nlohmann::json& r : g["constraints"]) EXPECT_NEAR(r["margin"].get<double>(), fix["margins"][r["name"].get<std::string>()].get<double>(), 1e-9) << r["name"];
}

TEST(CaseApply, NothingIsWrittenForAChangeTheLoaderRefusesOrAnExistingOut) {
  const std::filesystem::path dir = test::scratch_dir("case_apply_refusals");
  const std::filesystem::path copy = dir / "dct.toml";
  std::filesystem::copy_file(test::bundled_case("dct6.toml"), copy);
  const std::string original = test::read_text(copy);
  for (const std::string bad : {"gears.4.cone.angle_deg=nan", "gears.4.cone.angle_deg=90", "cone.no_such_key=1", "gears.9.cone.angle_deg=7", "nokey"}) {
    commands::CaseApplyOptions o = applying(copy, {bad});
    o.in_place = true;
    EXPECT_THROW((void)commands::case_apply(o), cases::CaseError) << bad;
    EXPECT_EQ(test::read_text(copy), original) << bad;
  }
  commands::CaseApplyOptions exists = applying(copy, {"gears.4.cone.angle_deg=6.9"});
  exists.out = copy;
  EXPECT_THROW((void)commands::case_apply(exists), commands::OptionsError);
  exists.in_place = true;
  std::string why;
  EXPECT_FALSE(exists.IsValid(&why));
  EXPECT_NE(why.find("not both"), std::string::npos) << why;
  EXPECT_FALSE(applying(copy, {}).IsValid(&why));
  commands::CaseApplyOptions dated = applying(copy, {"cone.angle_deg=7"});
  dated.date = "25.12.2026";
  EXPECT_FALSE(dated.IsValid(&why));
  // A preview writes nothing and says so in its diff's header.
  const commands::CaseApplyResult preview = commands::case_apply(applying(copy, {"cone.angle_deg=6.9"}));
  EXPECT_FALSE(preview.written);
  EXPECT_NE(preview.diff.find("(not written: a preview)"), std::string::npos);
  EXPECT_EQ(test::read_text(copy), original);
  // A value for every gear: [cone] and each gear table that sets its own (1st and 6th gear's
  // diameters), and the written file loads to what --set gives.
  commands::CaseApplyOptions every = applying(copy, {"cone.mean_diameter_mm=96"});
  every.out = dir / "every.toml";
  const commands::CaseApplyResult r = commands::case_apply(every);
  EXPECT_EQ(r.edited.hunks.size(), 3u) << r.diff;
  EXPECT_EQ(cases::case_set_to_json(cases::load_case_file(dir / "every.toml"))["gears"],
            cases::case_set_to_json(cases::load_case_file(copy, {"cone.mean_diameter_mm=96"}))["gears"]);
  // A text value is written as TOML text.
  const commands::CaseApplyResult word = commands::case_apply(applying(copy, {"gears.4.envelope.shifts=down"}));
  EXPECT_NE(word.diff.find("\n+envelope.shifts = \"down\"   # case apply 2026-12-25: was \"both\", from [envelope]\n"), std::string::npos) << word.diff;
}

// --from: check's fix by its pick, optimise's optimum (rounded, as its optimised_*.toml), a
// converged fit; each as the same --set words would write it, or refused naming why.
TEST(CaseApply, FromAResultsJsonWritesItsAnswer) {
  const std::filesystem::path dir = test::scratch_dir("case_apply_from");
  const std::filesystem::path copy = dir / "my_dct.toml";
  std::filesystem::copy_file(test::bundled_case("dct6.toml"), copy);
  auto write = [&](const std::string& name, const std::string& text) {
    test::write_text(dir / name, text);
    return dir / name;
  };
  auto diff_from = [&](const std::filesystem::path& result, const std::string& pick) {
    commands::CaseApplyOptions o = applying(copy, {});
    o.from = result;
    o.pick.which = pick;
    return commands::case_apply(o).edited.text;
  };
  auto diff_of = [&](const std::vector<std::string>& sets) { return commands::case_apply(applying(copy, sets)).edited.text; };
  const test::CliResult check = test::run_cli("--case '" + copy.string() + "' --set gears.4.chamfer.angle_deg=55 check --gear 4 --json", dir);
  ASSERT_EQ(check.exit_code, 0) << check.err;
  const std::filesystem::path check_json = write("check.json", check.out);
  const nlohmann::json fixes = nlohmann::json::parse(check.out)["gears"][0]["fixes"];
  const std::string alone = "gears.4.chamfer.angle_deg=" + common::shortest_number(fixes[1]["changes"][0]["to"].get<double>());
  EXPECT_EQ(diff_from(check_json, "chamfer_angle_deg"), diff_of({alone}));
  EXPECT_EQ(diff_from(check_json, "chamfer.angle_deg"), diff_of({alone})) << "the case key picks it as its name does";
  EXPECT_EQ(diff_from(check_json, ""), diff_from(check_json, "nearest"));
  EXPECT_THROW((void)diff_from(check_json, "bogus"), commands::OptionsError);
  const test::CliResult feasible = test::run_cli("--case '" + copy.string() + "' check --gear 4 --json", dir);
  EXPECT_THROW((void)diff_from(write("feasible.json", feasible.out), ""), commands::OptionsError) << "no fix to apply";

  const test::CliResult optimum = test::run_cli("--case '" + copy.string() + "' optimise --gear 4 --json --out '" + (dir / "opt").string() + "'", dir);
  ASSERT_EQ(optimum.exit_code, 0) << optimum.err;
  commands::CaseApplyOptions o = applying(copy, {});
  o.from = write("optimise.json", optimum.out);
  o.out = dir / "optimised.toml";
  ASSERT_TRUE(commands::case_apply(o).written);
  const cases::CaseSet optimised = cases::load_case_file(dir / "optimised.toml");
  const nlohmann::json written_gear = cases::case_to_json(optimised.gear(4));
  const nlohmann::json single = cases::case_to_json(cases::load_case_file(dir / "opt" / "optimised_gear4_nlopt.toml").gears.front());
  for (const char* section : {"cone", "chamfer"}) EXPECT_EQ(written_gear[section], single[section]) << section << ": the file optimise wrote";
  EXPECT_THROW((void)diff_from(o.from.value(), "nearest"), commands::OptionsError) << "an optimum is best or exact";

  const std::filesystem::path fit = write("fit.json", R"({"estimates": true, "status": "converged", "values": [{"key": "cone.friction_dynamic", "value": 0.1037}]})");
  EXPECT_EQ(diff_from(fit, ""), diff_of({"cone.friction_dynamic=0.1037"}));
  EXPECT_THROW((void)diff_from(write("at_bound.json", R"({"estimates": false, "status": "converged", "values": [{"key": "cone.friction_dynamic", "value": 0.2}]})"), ""),
               commands::OptionsError);
  EXPECT_THROW((void)diff_from(write("other.json", R"({"gears": []})"), ""), commands::OptionsError);
  EXPECT_THROW((void)diff_from(write("text.json", "not json"), ""), commands::OptionsError);
  std::filesystem::resize_file(write("huge.json", "{}"), (16u << 20) + 1);
  EXPECT_THROW((void)diff_from(dir / "huge.json", ""), commands::OptionsError) << "bounded before it is read";
}

TEST(CaseApplyCli, PrintsTheDiffWritesWithOutOrInPlaceAndRefusesBadInput) {
  const std::filesystem::path dir = test::scratch_dir("case_apply_cli");
  const std::filesystem::path copy = dir / "dct.toml";
  std::filesystem::copy_file(test::bundled_case("dct6.toml"), copy);
  const std::string original = test::read_text(copy);
  const test::CliResult preview = test::run_cli("case apply '" + copy.string() + "' --set gears.4.cone.angle_deg=6.9 --date 2026-12-25", dir);
  ASSERT_EQ(preview.exit_code, 0) << preview.err;
  EXPECT_NE(preview.out.find("+cone.angle_deg = 6.9   # case apply 2026-12-25: was 7 deg, from [cone]"), std::string::npos) << preview.out;
  EXPECT_NE(preview.err.find("a preview, nothing written"), std::string::npos) << preview.err;
  const test::CliResult json = test::run_cli("case apply '" + copy.string() + "' --set gears.4.cone.angle_deg=6.9 --json --out '" + (dir / "new.toml").string() + "'", dir);
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const nlohmann::json j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j["written"], (dir / "new.toml").string());
  EXPECT_EQ(j["changes"][0]["origin"], "[cone]");
  EXPECT_TRUE(std::filesystem::exists(dir / "new.toml"));
  for (const std::string& bad : std::vector<std::string>{"--set gears.4.cone.angle_deg=inf --in-place", "--set gears.4.cone.angle_deg=6.9 --in-place --out '" + (dir / "x.toml").string() + "'",
                                "--set gears.4.cone.angle_deg=6.9 --out '" + (dir / "new.toml").string() + "'", "--in-place",
                                "--set 'gears.4.cone.angle_deg=6.9; rm -rf /' --in-place", "--from '" + (dir / "none.json").string() + "' --in-place",
                                "--pick all --set cone.angle_deg=7 --in-place", "--set cone.angle_deg=7 --date nan --in-place",
                                "--set cone.angle_deg=7 --date '' --in-place", "--set cone.angle_deg=7 --date 2026-13 --in-place", "--set cone.angle_deg=7 --date 2026-13-01 --in-place",
                                "--from '" + (dir / "dct.toml").string() + "' --in-place"}) {
    const test::CliResult r = test::run_cli("case apply '" + copy.string() + "' " + bad, dir);
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("syncopt: error"), std::string::npos) << bad << ": " << r.err;
    EXPECT_EQ(test::read_text(copy), original) << bad;
  }
  const test::CliResult missing = test::run_cli("case apply '" + (dir / "none.toml").string() + "' --set cone.angle_deg=7", dir);
  EXPECT_EQ(missing.exit_code, 2) << missing.err;
}

} // namespace
} // namespace syncopt
