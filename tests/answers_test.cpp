// Issue 22: answers an engineer can act on. Plausibility warnings for a value far outside its
// bounds (with the unit slip that explains it), a broken relation blamed on the key the user set,
// and a study's verdict (feasible = engaged with every design margin; study_test.cpp checks the
// rows against the constraint modules).

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cases/case_loader.hpp"
#include "cases/case_relations.hpp"
#include "tests/support/run_cli.hpp"

namespace syncopt {
namespace {

std::string dct6() { return "--case '" + test::bundled_case("dct6.toml").string() + "' "; }

TEST(Issue22Plausibility, AConeDiameterInMetresIsAcceptedWithAWarningNamingTheSlip) {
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

TEST(Issue22Plausibility, RadiansTypedAsDegreesAndAPlausibleValueSaysNothing) {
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
TEST(Issue22Plausibility, ABrokenRelationIsBlamedOnTheKeyTheUserSet) {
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

} // namespace
} // namespace syncopt
