// Issue 22: answers an engineer can act on. Plausibility warnings for a value far outside its
// bounds (with the unit slip that explains it), a broken relation blamed on the key the user set,
// and a study's verdict (feasible = engaged with every design margin; study_test.cpp checks the
// rows against the constraint modules).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/cases/case_relations.hpp"
#include "syncopt/design/nearest_fix.hpp"
#include "syncopt/model/design_variables.hpp"
#include "syncopt/model/oil.hpp"
#include "syncopt/tests/support/run_cli.hpp"

namespace syncopt {
namespace {

std::string dct6() { return "--case '" + test::bundled_case("dct6.toml").string() + "' "; }

TEST(UnitPlausibility, AConeDiameterInMetresIsAcceptedWithAWarningNamingTheSlip) {
  const auto dir = test::scratch_dir("plausible_metres");
  const test::CliResult r = test::run_cli(dct6() + "--json check --gear 4 --set gears.4.cone.mean_diameter_mm=0.095", dir);
  ASSERT_LE(r.exit_code, 1) << r.err; // accepted: a verdict, not exit 2
  EXPECT_NE(r.err.find("syncopt: warning: --set #1 'gears.4.cone.mean_diameter_mm=0.095': gears.4.cone.mean_diameter_mm: value 0.095 mm is far outside its bounds"),
            std::string::npos) << r.err;
  EXPECT_NE(r.err.find("metres typed as mm? 95 mm would be inside"), std::string::npos) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("warnings")) << r.out.substr(0, 400);
  EXPECT_EQ(j.at("warnings").size(), 1u);
  EXPECT_EQ(j.at("warnings")[0].at("key"), "gears.4.cone.mean_diameter_mm");
}

TEST(UnitPlausibility, RadiansTypedAsDegreesAndAPlausibleValueSaysNothing) {
  cases::CaseSet set = cases::load_case_file(test::bundled_case("dct6.toml"), {"cone.angle_deg=1.2"});
  EXPECT_TRUE(set.warnings.empty()) << "1.2 deg is above a tenth of the lower bound: unusual, but no warning";
  model::Case c = set.gear(4);
  c.bounds.min(model::DesignVariable::ConeAngle) = 30 * model::kPi / 180; // bounds 30..45 deg
  c.bounds.max(model::DesignVariable::ConeAngle) = 45 * model::kPi / 180;
  c.cone.angle_rad = 0.6 * model::kPi / 180;                              // 0.6 "deg": 34.4 deg if it were radians
  const std::vector<cases::Violation> w = cases::implausible_values(c);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].key, "cone.angle_deg");
  EXPECT_NE(w[0].message.find("radians typed as degrees? 34.3775 deg would be inside"), std::string::npos) << w[0].message;
  EXPECT_TRUE(cases::load_case_file(test::bundled_case("dct6.toml")).warnings.empty());
  const test::CliResult plain = test::run_cli(dct6() + "check --gear 4", test::scratch_dir("plausible_none"));
  EXPECT_EQ(plain.err.find("warning"), std::string::npos) << plain.err;
}

// A relation broken by a --set names the key that was set, not the other key of the relation.
TEST(CaseRelations, ABrokenRelationIsBlamedOnTheKeyTheUserSet) {
  try {
    cases::load_case_file(test::bundled_case("dct6.toml"), {"chamfer.pitch_diameter_mm=0.12"});
    FAIL() << "a pitch diameter of 0.12 mm was accepted";
  } catch (const cases::CaseError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("--set #1 'chamfer.pitch_diameter_mm=0.12': chamfer.pitch_diameter_mm: gear chamfer overlap must be below half the tooth pitch"),
              std::string::npos) << what;
    EXPECT_EQ(what.find("chamfer.gear_overlap_mm:"), std::string::npos) << what;
  }
  // The relation's other key, when it is the one set, is named too.
  try {
    cases::load_case_file(test::bundled_case("dct6.toml"), {"cone.friction_dynamic=0.2"});
    FAIL() << "dynamic above static friction was accepted";
  } catch (const cases::CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("cone.friction_dynamic: static friction"), std::string::npos) << e.what();
  }
}

// The actuator's bounds (M48) come in pairs and in order: the relation table names the missing
// one; the loader refuses crossed bounds by the key set; dct6 gives both pairs.
TEST(CaseRelations, TheActuatorsBoundsComeInPairsAndInOrder) {
  const cases::CaseSet set = cases::load_case_file(test::bundled_case("dct6.toml"));
  ASSERT_EQ(set.gear(3).bounds.supply_pressure_max_pa, 30e5);
  ASSERT_EQ(set.gear(3).bounds.piston_diameter_min_m, 12e-3);
  EXPECT_TRUE(cases::violations_of(set.gear(3)).empty());
  auto names = [](const model::Case& c, const std::string& key, const std::string& message) {
    const std::vector<cases::Violation> v = cases::violations_of(c);
    const bool found = std::any_of(v.begin(), v.end(), [&](const cases::Violation& x) { return x.key == key && x.message.find(message) != std::string::npos; });
    EXPECT_TRUE(found) << key << ": " << message;
  };
  model::Case c = set.gear(3);
  c.bounds.supply_pressure_max_pa.reset();
  names(c, "bounds.supply_pressure_max_bar", "missing: bounds.supply_pressure_min_bar and bounds.supply_pressure_max_bar go together");
  c = set.gear(3);
  c.bounds.piston_diameter_min_m.reset();
  names(c, "bounds.piston_diameter_min_mm", "missing: bounds.piston_diameter_min_mm and bounds.piston_diameter_max_mm go together");
  auto refused = [](const std::vector<std::string>& sets, const std::string& expected) {
    try {
      cases::load_case_file(test::bundled_case("dct6.toml"), sets);
      ADD_FAILURE() << sets.front() << " was accepted";
    } catch (const cases::CaseError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  refused({"bounds.supply_pressure_max_bar=15"}, "bounds.supply_pressure_max_bar: the upper bound is not above the lower bound");
  refused({"bounds.piston_diameter_min_mm=NaN"}, "bounds.piston_diameter_min_mm");
}

// check --compare-set: the case against itself under changes, B as check sees the case with those
// --set lines; --out writes the comparison page beside compare.json, its tables the JSON's numbers.
TEST(CheckCompare, ACaseAgainstItselfUnderChangesWritesThePage) {
  const auto dir = test::scratch_dir("compare_set");
  const std::string a_path = test::bundled_case("dct6.toml").string();
  const test::CliResult r =
      test::run_cli("--json --case '" + a_path + "' check --gear 4 --compare-set gears.4.chamfer.angle_deg=55.81 --out '" + (dir / "page").string() + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("b").get<std::string>(), a_path + " with --set gears.4.chamfer.angle_deg=55.81");
  const test::CliResult cb = test::run_cli("--json --case '" + a_path + "' --set gears.4.chamfer.angle_deg=55.81 check --gear 4", dir);
  const nlohmann::json jb = nlohmann::json::parse(cb.out).at("gears")[0];
  const nlohmann::json& g = j.at("gears")[0];
  for (std::size_t k = 0; k < jb.at("constraints").size(); ++k)
    EXPECT_EQ(g.at("constraints")[k].at("margin_b").get<double>(), jb.at("constraints")[k].at("margin").get<double>());
  ASSERT_EQ(g.at("changed").size(), 1u);
  EXPECT_EQ(g.at("changed")[0].at("key"), "chamfer.angle_deg");
  // The page: every margin as the JSON gives it, to a tenth of a point.
  const std::string md = test::read_text(dir / "page" / "compare.md");
  EXPECT_NE(md.find("# Design comparison"), std::string::npos);
  for (const nlohmann::json& c : g.at("constraints")) {
    char row[160];
    std::snprintf(row, sizeof row, "| %s | %.1f | %.1f | %.1f |", c.at("name").get<std::string>().c_str(), c.at("margin_a").get<double>() * 100,
                  c.at("margin_b").get<double>() * 100, c.at("difference").get<double>() * 100);
    EXPECT_NE(md.find(row), std::string::npos) << row;
  }
  EXPECT_NE(md.find("| `chamfer.angle_deg` | 60.0 | 55.81 |"), std::string::npos) << md.substr(0, 2000);
  for (const char* file : {"compare.json", "compare.txt", "compare.html"}) EXPECT_TRUE(std::filesystem::exists(dir / "page" / file)) << file;
  const test::CliResult both = test::run_cli("check --compare '" + a_path + "' '" + a_path + "' --compare-set cone.angle_deg=7", dir);
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.err.find("--compare excludes --compare-set"), std::string::npos) << both.err;
}

// check --compare: each side's margins are check's own for that file; the difference and the keys
// that differ follow.
TEST(CheckCompare, TwoVariantsSideBySideAgreeWithCheckOfEach) {
  const auto dir = test::scratch_dir("compare");
  std::string b = test::read_text(test::bundled_case("dct6.toml"));
  const std::size_t at = b.find("\nangle_deg = 7.0");
  ASSERT_NE(at, std::string::npos);
  b.replace(at, 16, "\nangle_deg = 6.8");
  test::write_text(dir / "b.toml", b);
  const std::string a_path = test::bundled_case("dct6.toml").string(), b_path = (dir / "b.toml").string();
  const test::CliResult r = test::run_cli("--json check --gear 4 --compare '" + a_path + "' '" + b_path + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const test::CliResult ca = test::run_cli("--json --case '" + a_path + "' check --gear 4", dir);
  const test::CliResult cb = test::run_cli("--json --case '" + b_path + "' check --gear 4", dir);
  ASSERT_LE(ca.exit_code, 1) << ca.err;
  ASSERT_LE(cb.exit_code, 1) << cb.err;
  const nlohmann::json ja = nlohmann::json::parse(ca.out).at("gears")[0], jb = nlohmann::json::parse(cb.out).at("gears")[0];
  const nlohmann::json& g = j.at("gears")[0];
  EXPECT_EQ(g.at("gear"), 4);
  EXPECT_EQ(g.at("a").at("feasible"), ja.at("feasible"));
  EXPECT_EQ(g.at("b").at("engagement_time_s"), jb.at("engagement_time_s"));
  ASSERT_EQ(g.at("constraints").size(), ja.at("constraints").size());
  for (std::size_t k = 0; k < ja.at("constraints").size(); ++k) {
    const nlohmann::json& c = g.at("constraints")[k];
    EXPECT_EQ(c.at("name"), ja.at("constraints")[k].at("name"));
    EXPECT_EQ(c.at("margin_a").get<double>(), ja.at("constraints")[k].at("margin").get<double>());
    EXPECT_EQ(c.at("margin_b").get<double>(), jb.at("constraints")[k].at("margin").get<double>());
    EXPECT_DOUBLE_EQ(c.at("difference").get<double>(), c.at("margin_b").get<double>() - c.at("margin_a").get<double>());
  }
  ASSERT_EQ(g.at("changed").size(), 1u) << g.at("changed").dump();
  EXPECT_EQ(g.at("changed")[0].at("key"), "cone.angle_deg");
  EXPECT_EQ(g.at("changed")[0].at("a").get<double>(), 7.0);
  EXPECT_EQ(g.at("changed")[0].at("b").get<double>(), 6.8);
  // A lined B against the unlined A: the lining's constraints are B's alone (A's side null), the
  // shared ones paired by name.
  const std::string lined_path = test::bundled_case("dct6_lined.toml").string();
  const test::CliResult lined = test::run_cli("--json check --gear 4 --compare '" + a_path + "' '" + lined_path + "'", dir);
  ASSERT_EQ(lined.exit_code, 0) << lined.err;
  const nlohmann::json lined_json = nlohmann::json::parse(lined.out);
  const nlohmann::json& lg = lined_json.at("gears")[0];
  ASSERT_EQ(lg.at("constraints").size(), ja.at("constraints").size() + 2) << "cone_lock_end_of_life and ring_temperature";
  const nlohmann::json& worn = lg.at("constraints")[ja.at("constraints").size()];
  EXPECT_EQ(worn.at("name"), "cone_lock_end_of_life");
  EXPECT_TRUE(worn.at("margin_a").is_null());
  EXPECT_TRUE(worn.at("difference").is_null());
  EXPECT_NEAR(worn.at("margin_b").get<double>(), lg.at("constraints")[0].at("margin_b").get<double>(), 1e-12) << "no rise: the new lock's";
  const test::CliResult lined_text = test::run_cli("check --gear 4 --compare '" + a_path + "' '" + lined_path + "'", dir);
  EXPECT_NE(lined_text.out.find("(judged for one design only)"), std::string::npos) << lined_text.out;
  // The text says the same, and bad uses are exit 2.
  const test::CliResult text = test::run_cli("check --gear 4 --compare '" + a_path + "' '" + b_path + "'", dir);
  EXPECT_NE(text.out.find("cone.angle_deg: 7.0 -> 6.8"), std::string::npos) << text.out;
  EXPECT_EQ(test::run_cli("--case '" + a_path + "' check --compare '" + a_path + "' '" + b_path + "'", dir).exit_code, 2);
  EXPECT_EQ(test::run_cli("check --compare '" + a_path + "'", dir).exit_code, 2);
  EXPECT_EQ(test::run_cli("check --strict --compare '" + a_path + "' '" + b_path + "'", dir).exit_code, 2);
  const test::CliResult empty = test::run_cli("check --compare '" + a_path + "' ''", dir);
  EXPECT_EQ(empty.exit_code, 2) << empty.err;
  EXPECT_NE(empty.err.find("--compare"), std::string::npos) << empty.err;
  const test::CliResult missing = test::run_cli("check --compare '" + a_path + "' '" + (dir / "none.toml").string() + "'", dir);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("none.toml"), std::string::npos) << missing.err;
}

// The smallest fix by optimisation against a brute-force grid over the variables the fix moves
// (gear 1 of dct6 fails block-out and indexing, the chamfer's k R_I; the radius-ratio bound makes
// the cone diameter move with the pitch diameter): no feasible grid point is nearer than the fix
// by more than a grid cell's diagonal.
TEST(SmallestFix, NoFeasibleGridPointIsNearerThanTheFix) {
  const model::Case c = cases::load_case_file(test::bundled_case("dct6.toml")).gear(1);
  optim::SolverOptions options;
  options.max_evaluations = 300;
  options.threads = 2;
  const std::vector<design::DesignFix> fixes = design::smallest_fixes(c, 2, options);
  ASSERT_FALSE(fixes.empty());
  const design::DesignFix& best = fixes.front();
  ASSERT_TRUE(best.feasible);
  // Brute force over the variables the fix moved by more than 1 % of their span, the others held.
  design::SynchroniserProblem problem(c, c.cone.count, design::Objective::Design, 2);
  const std::vector<optim::Variable> v = problem.variables();
  const std::vector<double> x0 = problem.start();
  std::vector<std::size_t> moved;
  for (std::size_t i = 0; i < 4; ++i)
    if (std::abs(best.x[i] - x0[i]) > 0.01 * (v[i].upper - v[i].lower)) moved.push_back(i);
  ASSERT_GE(moved.size(), 2u);
  ASSERT_LE(moved.size(), 3u);
  double nearest = INFINITY;
  const int n = 10;
  const int cells = moved.size() == 2 ? (n + 1) * (n + 1) : (n + 1) * (n + 1) * (n + 1);
  for (int k = 0; k < cells; ++k) {
    std::vector<double> x = x0;
    int rest = k;
    for (std::size_t m : moved) {
      x[m] = v[m].lower + (v[m].upper - v[m].lower) * (rest % (n + 1)) / n;
      rest /= n + 1;
    }
    const double d = design::scaled_distance(problem, x);
    if (d >= nearest) continue;
    // The optimiser's margins first (the closed-form ones alone rule out most of the grid), then
    // the re-check `check` would make.
    const design::DesignEvaluation e = problem.evaluator().evaluate(problem.design(x));
    const optim::PointValues values = problem.values_of(e, x);
    if (std::any_of(values.constraints.begin(), values.constraints.end(), [](double m) { return m < 0; })) continue;
    if (problem.evaluator().recheck(e).feasible) nearest = d;
  }
  ASSERT_TRUE(std::isfinite(nearest)) << "the grid finds a feasible design";
  EXPECT_LE(best.distance, nearest + std::sqrt(static_cast<double>(moved.size())) / n) << "within a grid cell's diagonal";
}

// check's fixes are ready to apply: the first fix's --set line makes the gear feasible.
TEST(SmallestFixCli, CheckPrintsAFixThatRestoresTheGearWhenApplied) {
  const auto dir = test::scratch_dir("fix_applied");
  const test::CliResult r = test::run_cli(dct6() + "--json check --gear 1", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json g = nlohmann::json::parse(r.out).at("gears")[0];
  ASSERT_FALSE(g.at("feasible").get<bool>());
  ASSERT_TRUE(g.contains("fixes"));
  ASSERT_FALSE(g.at("fixes").empty());
  const nlohmann::json& fix = g.at("fixes")[0];
  EXPECT_TRUE(fix.at("feasible").get<bool>());
  EXPECT_FALSE(fix.at("changes").empty());
  for (const auto& c : fix.at("changes")) EXPECT_NE(c.at("from"), c.at("to")) << "never a no-op";
  const std::string set = fix.at("set").get<std::string>();
  EXPECT_EQ(set.rfind("--set gears.1.", 0), 0u) << set;
  // The patch's "was" for people: 60 deg, not the unit conversion's 59.99999999999999 (issue 36 item 15).
  EXPECT_NE(fix.at("toml").get<std::string>().find("# was 60 deg"), std::string::npos) << fix.at("toml");
  const test::CliResult applied = test::run_cli(dct6() + set + " --json check --gear 1", dir);
  ASSERT_EQ(applied.exit_code, 0) << applied.err;
  const nlohmann::json after = nlohmann::json::parse(applied.out).at("gears")[0];
  EXPECT_TRUE(after.at("feasible").get<bool>()) << set;
  EXPECT_EQ(after.at("engagement_time_s"), fix.at("engagement_time_s"));
  EXPECT_FALSE(after.contains("fixes")) << "a feasible gear needs none";
}

// The report's verdict banner offers the fixes that check prints (one fix everywhere) as a table, each
// row with its case apply line, and no longer the enumeration of kinds.
TEST(SmallestFixCli, TheReportBannerNamesTheFixCheckPrints) {
  const auto dir = test::scratch_dir("fix_banner");
  const test::CliResult r = test::run_cli(dct6() + "--json check --gear 1 --out '" + (dir / "r").string() + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json g = nlohmann::json::parse(r.out).at("gears")[0];
  ASSERT_FALSE(g.at("fixes").empty());
  const std::string set = g.at("fixes")[0].at("set").get<std::string>();
  const std::string md = test::read_text(dir / "r" / "report.md");
  EXPECT_NE(md.find("| gear | free | change | distance | engages [ms] | nearest limit | write it into the case |"), std::string::npos) << md.substr(0, 3000);
  EXPECT_NE(md.find("| 1 | all variables | cone.angle_deg "), std::string::npos) << md.substr(0, 3000);
  EXPECT_NE(md.find("`syncopt case apply "), std::string::npos) << "each row's command";
  EXPECT_NE(md.find(set), std::string::npos) << set;
  EXPECT_EQ(md.find("the smallest evaluated change of each kind"), std::string::npos);
  // Beside it, what the drag must give at the worst point of each violated drag constraint.
  ASSERT_FALSE(g.at("drag_relief").empty());
  // (indexing shares block_out's limit and worst point: one line for both)
  EXPECT_NE(md.find("block_out and indexing need "), std::string::npos);
}

// Issue 36 item 9: a design that fails only by its alignment band (every margin positive, 1.05 %
// of the pitch failing against the 1 % allowed) gives the nearest search from the case's design
// nothing to follow; check said "none found" while prices found a feasible optimum (178.22 ms).
TEST(SmallestFixSearch, AGearFailingOnlyByItsAlignmentBandGetsAFixFromAnotherStart) {
  const std::vector<std::string> sets = {"gears.3.cone.angle_deg=6.99", "gears.3.cone.mean_diameter_mm=77.2",
                                         "gears.3.chamfer.angle_deg=70.60", "synchronisers.S13.chamfer.pitch_diameter_mm=87.5"};
  const model::Case c = cases::load_case_file(test::bundled_case("dct6.toml"), sets).gear(3);
  const constraints::GearAssessment a = constraints::assess_gear(c);
  ASSERT_FALSE(a.feasible);
  for (const auto& r : a.constraints) EXPECT_TRUE(r.satisfied()) << r.name << ": only the band fails";
  EXPECT_FALSE(a.alignments.acceptable());
  EXPECT_TRUE(design::violated_over_bounds(c, a.map).empty());
  const std::vector<design::DesignFix> fixes = design::check_fixes(c, {});
  ASSERT_FALSE(fixes.empty());
  ASSERT_TRUE(fixes.front().feasible) << "a feasible design exists in the bounds (prices finds one)";
  // Applied as check prints it, the fix passes check.
  model::Case fixed = c;
  for (std::size_t i = 0; i < model::kDesignVariableCount; ++i)
    model::design_variables()[i].si(fixed) = fixes.front().x[i] * model::design_variables()[i].si_per_unit;
  EXPECT_TRUE(constraints::assess_gear(fixed).feasible);
}

// Issue 36 item 15: one design is one fix. dct6 gear 4 with a 5 deg cone: the search over all
// variables moves only the cone angle, as the cone angle's own search does; it was printed twice
// ("all variables" and "cone_angle_deg alone") with the same --set line.
TEST(SmallestFixSearch, OneDesignIsListedOnce) {
  const model::Case c = cases::load_case_file(test::bundled_case("dct6.toml"), {"gears.4.cone.angle_deg=5"}).gear(4);
  const std::vector<design::DesignFix> fixes = design::check_fixes(c, {});
  ASSERT_FALSE(fixes.empty());
  ASSERT_TRUE(fixes.front().feasible);
  for (std::size_t i = 0; i < fixes.size(); ++i)
    for (std::size_t j = i + 1; j < fixes.size(); ++j)
      EXPECT_NE(fixes[i].x, fixes[j].x) << "fixes " << i << " and " << j << " are one design";
}

// "No design within the bounds restores it" only where it is proven: dct6 gear 4 at -20 degC,
// whose cold drag exceeds T_C,max even at the most favourable corner of the bounds.
TEST(SmallestFixCli, NoFixIsSaidProvenOnlyWhereTheClosedFormsProveIt) {
  const model::Case c =
      constraints::over_drag_map_temperatures(cases::load_case_file(test::bundled_case("dct6.toml")).gear(4), {-20 + model::kCelsiusToKelvin});
  const constraints::GearAssessment a = constraints::assess_gear(c);
  ASSERT_FALSE(a.feasible);
  const std::vector<std::string> proven = design::violated_over_bounds(c, a.map);
  ASSERT_FALSE(proven.empty());
  EXPECT_EQ(proven.front(), "sync_capacity");
  EXPECT_TRUE(design::check_fixes(c, {}).empty()) << "no search where none can succeed";
  const auto dir = test::scratch_dir("proven_none");
  const test::CliResult r = test::run_cli(dct6() + "check --gear 4 --oil-temp -20", dir);
  EXPECT_NE(r.out.find("no design within the bounds restores it: sync_capacity"), std::string::npos) << r.out;
  const test::CliResult warm = test::run_cli(dct6() + "check --gear 3 --set gears.3.cone.angle_deg=6.99 --set gears.3.cone.mean_diameter_mm=77.2 "
                                                     "--set gears.3.chamfer.angle_deg=70.60 --set synchronisers.S13.chamfer.pitch_diameter_mm=87.5",
                                             dir);
  ASSERT_EQ(warm.exit_code, 0) << warm.err;
  EXPECT_EQ(warm.out.find("no design within the bounds"), std::string::npos) << warm.out;
}

} // namespace
} // namespace syncopt
