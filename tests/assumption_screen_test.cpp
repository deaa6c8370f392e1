// Issue 22, item 5: which assumed values can change the verdict. The screen's verdicts against
// `check`'s assessment re-run directly at the ends of each range, its linear prediction against
// a margin that is linear in the value, and the rules of which gears a value reaches.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "syncopt/cases/assumptions.hpp"
#include "syncopt/cases/case_loader.hpp"
#include "syncopt/constraints/assessment.hpp"
#include "syncopt/design/assumption_screen.hpp"
#include "syncopt/tests/support/run_cli.hpp"

namespace syncopt {
namespace {

const std::filesystem::path& dct6_path() {
  static const std::filesystem::path p = test::bundled_case("dct6.toml");
  return p;
}

// dct6's gear 4 screened once over +-20 % (about 2 s).
const design::AssumptionScreen& gear4_screen() {
  static const design::AssumptionScreen screen = [] {
    design::ScreenOptions o;
    o.gears = {4};
    o.threads = 2;
    return design::screen_assumptions(cases::CaseSource::from_file(dct6_path()), {}, cases::assumed_values_of_file(dct6_path().string()), o);
  }();
  return screen;
}

const design::ScreenedAssumption& entry(const std::string& key) {
  const auto& ranked = gear4_screen().ranked;
  const auto it = std::find_if(ranked.begin(), ranked.end(), [&](const design::ScreenedAssumption& a) { return a.assumed.key == key; });
  if (it == ranked.end()) throw std::runtime_error(key + " was not screened");
  return *it;
}

constraints::GearAssessment direct(const std::string& key, double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.17g", value);
  return constraints::assess_gear(cases::load_case_file(dct6_path(), {key + "=" + text}).gear(4));
}

// Every end of these ranges assessed directly: where `check`'s verdict differs from the case's,
// the screen lists the value as changing it, at that end; where it does not, the screen's re-run
// (if any) agrees. The keys span a closed-form margin, a package bound, the actuator (thermal),
// a drag value and one that changes nothing.
TEST(AssumptionScreen, EveryVerdictChangeFoundByDirectAssessmentIsListed) {
  const bool nominal = constraints::assess_gear(cases::load_case_file(dct6_path()).gear(4)).feasible;
  ASSERT_TRUE(nominal) << "dct6 gear 4 is feasible as written";
  int changes = 0;
  for (const std::string key : {"cone.friction_static", "bounds.max_sleeve_travel_mm", "actuator.piston_diameter_mm",
                                "sleeve.mass_kg", "oil.viscosity_40c_mm2_s", "cone.face_width_mm"}) {
    const design::ScreenedAssumption& a = entry(key);
    ASSERT_EQ(a.gears.size(), 1u) << key;
    const design::ScreenedGear& g = a.gears[0];
    EXPECT_EQ(g.feasible, nominal) << key;
    for (const design::ScreenedEnd* end : {&g.low, &g.high}) {
      ASSERT_TRUE(end->refused.empty()) << key << ": " << end->refused;
      const bool at_end = direct(key, end->value).feasible;
      if (at_end != nominal) {
        ++changes;
        ASSERT_TRUE(end->feasible.has_value()) << key << " at " << end->value << " changes the verdict, the screen predicted share "
                                               << end->share;
        EXPECT_EQ(*end->feasible, at_end) << key;
        EXPECT_TRUE(a.flips()) << key;
      } else if (end->feasible) {
        EXPECT_EQ(*end->feasible, at_end) << key;
      }
    }
  }
  EXPECT_EQ(changes, 4) << "friction_static high, sleeve travel low, piston diameter high and face width low each change it";
  EXPECT_FALSE(entry("sleeve.mass_kg").flips());
  // Ranked: the values that change the verdict before those that do not.
  const auto& ranked = gear4_screen().ranked;
  const auto first_stable = std::find_if(ranked.begin(), ranked.end(), [](const auto& a) { return !a.flips(); });
  EXPECT_TRUE(std::all_of(first_stable, ranked.end(), [](const auto& a) { return !a.flips(); }));
}

// Issue 36 item 10: the linear screen alone decided which ends to re-check. The open clutch's
// radius at -20 % makes gear 4 infeasible (thermal -1.3 %) although its derivative at the case
// predicts +2.0 %; an end pulled in by a relation sat 3e-12 mm inside it. Every end is now
// evaluated, and `check` re-run where the evaluated margin is half way to the other verdict.
TEST(AssumptionScreen, EveryEndIsEvaluatedSoAMarginThatBendsOverTheRangeIsCaught) {
  const design::ScreenedAssumption& clutch = entry("clutch2.outer_radius_mm");
  const design::ScreenedEnd& low = clutch.gears[0].low;
  ASSERT_TRUE(low.evaluated_margin.has_value());
  EXPECT_GT(low.predicted_margin, 0) << "the linear prediction misses it";
  EXPECT_LT(*low.evaluated_margin, 0);
  EXPECT_EQ(direct("clutch2.outer_radius_mm", low.value).feasible, false);
  ASSERT_TRUE(low.feasible.has_value()) << "check re-run at that end";
  EXPECT_FALSE(*low.feasible);
  EXPECT_TRUE(clutch.flips());
  // Not a hair inside the relation that ends the Couette radius' range (at the bore, 18.5 mm).
  const design::ScreenedAssumption& couette = entry("shafts.couette_inner_radius_mm");
  EXPECT_FALSE(couette.gears[0].high.limited_by.empty());
  EXPECT_LT(couette.high, 18.5 - 1e-4);
  EXPECT_GT(couette.high, 18.4);
  for (const auto& a : gear4_screen().ranked)
    for (const auto& g : a.gears)
      for (const design::ScreenedEnd* e : {&g.low, &g.high})
        if (e->refused.empty()) {
          EXPECT_TRUE(e->evaluated_margin.has_value()) << a.assumed.key;
        }
}

// A given range is evaluated at its ends too: a 5 mm piston cannot block out the drag.
TEST(AssumptionScreen, AGivenRangesFarEndThatFailsIsFound) {
  design::ScreenOptions o;
  o.gears = {4};
  o.threads = 2;
  o.ranges = {{"actuator.piston_diameter_mm", 5, 15}};
  const std::vector<cases::AssumedValue> assumed = {{"actuator.piston_diameter_mm", "15.0", "test", 91}};
  const design::AssumptionScreen s = design::screen_assumptions(cases::CaseSource::from_file(dct6_path()), {}, assumed, o);
  ASSERT_EQ(s.ranked.size(), 1u);
  const design::ScreenedEnd& low = s.ranked[0].gears[0].low;
  EXPECT_EQ(low.value, 5);
  ASSERT_TRUE(low.feasible.has_value());
  EXPECT_FALSE(*low.feasible);
  EXPECT_TRUE(s.ranked[0].flips());
}

// cone_lock's margin is linear in the static friction ((M20): mu_C,S (1 + scatter) / sin alpha
// against 1 - margin), so the linear prediction at the range's end is the margin itself.
TEST(AssumptionScreen, TheLinearPredictionOfALinearMarginIsExact) {
  const design::ScreenedAssumption& a = entry("cone.friction_static");
  EXPECT_NEAR(a.value, 0.11, 1e-12);
  EXPECT_NEAR(a.high, 0.132, 1e-12);
  const design::ScreenedEnd& high = a.gears[0].high;
  ASSERT_EQ(high.predicted_deciding, "cone_lock");
  const auto results = direct("cone.friction_static", a.high).constraints;
  const auto lock = std::find_if(results.begin(), results.end(), [](const auto& r) { return r.name == "cone_lock"; });
  ASSERT_NE(lock, results.end());
  EXPECT_NEAR(high.predicted_margin, lock->margin, 1e-6);
  EXPECT_LT(lock->margin, 0);
  EXPECT_GE(high.share, 1.0);
}

// A shared value reaches the gears that do not override it; a gear's own value its gear alone;
// whole numbers are choices, not screened; given ranges are checked against the key.
TEST(AssumptionScreen, AValueReachesTheGearsThatTakeIt) {
  const cases::CaseSource source = cases::CaseSource::from_file(dct6_path());
  design::ScreenOptions o;
  o.threads = 2;
  o.gears = {1, 6};
  const std::vector<cases::AssumedValue> assumed = {{"cone.mean_diameter_mm", "95.0", "test", 113},
                                                    {"gears.6.cone.mean_diameter_mm", "90.0", "test", 211},
                                                    {"gears.1.cone.count", "3", "test", 191},
                                                    {"cone.face_width_mm", "8.0", "test", 117}};
  const design::AssumptionScreen s = design::screen_assumptions(source, {}, assumed, o);
  auto gears_of = [&](const std::string& key) {
    std::vector<int> out;
    for (const auto& a : s.ranked)
      if (a.assumed.key == key)
        for (const auto& g : a.gears) out.push_back(g.gear);
    return out;
  };
  EXPECT_TRUE(gears_of("cone.mean_diameter_mm").empty()) << "gears 1 and 6 both give their own diameter";
  EXPECT_EQ(gears_of("gears.6.cone.mean_diameter_mm"), std::vector<int>{6});
  EXPECT_EQ(gears_of("cone.face_width_mm"), (std::vector<int>{1, 6}));
  auto skipped = [&](const std::string& start) {
    return std::any_of(s.skipped.begin(), s.skipped.end(), [&](const std::string& t) { return t.rfind(start, 0) == 0; });
  };
  EXPECT_TRUE(skipped("cone.mean_diameter_mm: every selected gear overrides it"));
  EXPECT_TRUE(skipped("gears.1.cone.count: a whole number"));

  o.ranges = {{"cone.face_width_mm", 0.0, 10.0}};
  EXPECT_THROW(design::screen_assumptions(source, {}, assumed, o), cases::CaseError) << "0 mm is outside (0, ...]";
  o.ranges = {{"cone.angle_deg", 6.0, 8.0}};
  EXPECT_THROW(design::screen_assumptions(source, {}, assumed, o), cases::CaseError) << "not an assumed value";
  o.ranges = {{"cone.face_width_mm", 7.0, 9.0}};
  const design::AssumptionScreen given = design::screen_assumptions(source, {}, assumed, o);
  const auto face = std::find_if(given.ranked.begin(), given.ranked.end(), [](const auto& a) { return a.assumed.key == "cone.face_width_mm"; });
  ASSERT_NE(face, given.ranked.end());
  EXPECT_TRUE(face->given_range);
  EXPECT_DOUBLE_EQ(face->low, 7.0);
  EXPECT_DOUBLE_EQ(face->gears[0].high.value, 9.0);
}

TEST(AssumptionsCli, TheCommandRefusesBadRangesAndWritesJson) {
  const auto dir = test::scratch_dir("assumptions_cli");
  const std::string c = "--case '" + dct6_path().string() + "' ";
  for (const std::string bad : {"assumptions --range-pct nan", "assumptions --range-pct 0", "assumptions --range cone.face_width_mm=7",
                                "assumptions --range cone.face_width_mm=7:inf", "assumptions --range cone.angle_deg=6:8"}) {
    const test::CliResult r = test::run_cli(c + bad, dir);
    EXPECT_EQ(r.exit_code, 2) << bad << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << bad;
  }
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "the JSON run screens a whole gear (about 30 s under ASan); the bad inputs above ran";
#endif
  const test::CliResult r = test::run_cli(c + "--json assumptions --gear 6", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("provenance"));
  bool friction = false;
  for (const auto& a : j.at("assumptions"))
    if (a.at("key") == "cone.friction_static") {
      friction = true;
      EXPECT_TRUE(a.at("changes_verdict").get<bool>());
      EXPECT_EQ(a.at("gears")[0].at("high").at("check_feasible"), false);
    }
  EXPECT_TRUE(friction);
}

} // namespace
} // namespace syncopt
