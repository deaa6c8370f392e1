// Issue 40 item 2: fixes an engineer can build. A fix asked for a margin keeps every condition
// that far above its required margin; one asked for a drawing tolerance holds at both ends of it.
// Each fix is re-checked here by the constraint modules on the design as `case apply` writes it,
// not by the search's own re-check.

#include <gtest/gtest.h>

#include <algorithm>

#include <nlohmann/json.hpp>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/constraints/assessment.hpp"
#include "syncopt/constraints/closed_form.hpp"
#include "syncopt/constraints/names.hpp"
#include "syncopt/design/nearest_fix.hpp"
#include "syncopt/model/design_variables.hpp"
#include "syncopt/tests/support/run_cli.hpp"

namespace syncopt {
namespace {

// The README's first design check: dct6's gear 4 with the flatter 55 deg chamfer fails blocking.
model::Case flat_chamfer_gear4() {
  return cases::load_case_file(test::bundled_case("dct6.toml"), {"gears.4.chamfer.angle_deg=55"}).gear(4);
}

model::Case with_design(model::Case c, const std::vector<double>& x) {
  for (std::size_t i = 0; i < model::kDesignVariableCount; ++i)
    model::design_variables()[i].si(c) = x[i] * model::design_variables()[i].si_per_unit;
  return c;
}

// Every margin of `a` at least `margin`: each constraint as reported, geometry by its terms (a
// variable's own bounds are the search's box, not a condition with a margin).
void expect_margins_at_least(const constraints::GearAssessment& a, double margin, const std::string& what) {
  for (const constraints::ConstraintResult& r : a.constraints) {
    if (r.name == constraints::names::kGeometry) continue;
    EXPECT_GE(r.margin, margin - 1e-12) << what << ": " << r.name << " " << r.margin;
  }
  for (const constraints::ConstraintResult& t : constraints::geometry_terms(a.design)) {
    const bool bound = t.condition.size() > 4 && (t.condition.ends_with("_min") || t.condition.ends_with("_max")) &&
                       t.condition.rfind("radius_ratio", 0) != 0;
    if (!bound) {
      EXPECT_GE(t.margin, margin - 1e-12) << what << ": geometry " << t.condition << " " << t.margin;
    }
  }
}

TEST(FixRequirements, AFixAskedTwoPointsKeepsEveryMarginTwoPointsAboveItsRequiredOne) {
  const model::Case c = flat_chamfer_gear4();
  ASSERT_FALSE(constraints::assess_gear(c).feasible);
  design::FixRequirements asked;
  asked.margin = 0.02;
  const std::vector<design::DesignFix> fixes = design::check_fixes(c, {}, asked);
  ASSERT_FALSE(fixes.empty());
  ASSERT_TRUE(fixes.front().feasible);
  int checked = 0;
  for (const design::DesignFix& f : fixes) {
    if (!f.feasible) continue;
    const constraints::GearAssessment a = constraints::assess_gear(with_design(c, f.x));
    EXPECT_TRUE(a.feasible);
    expect_margins_at_least(a, 0.02, "fix " + std::to_string(checked));
    ASSERT_TRUE(f.smallest.has_value());
    EXPECT_GE(f.smallest->margin, 0.02);
    ++checked;
  }
  EXPECT_GE(checked, 2) << "the search over all variables and at least one alone";
  // Without the buffer the nearest fix sits on blocking's required 5 %: the buffer moved it.
  const std::vector<design::DesignFix> plain = design::check_fixes(c, {});
  ASSERT_TRUE(plain.front().feasible);
  const constraints::GearAssessment nearest = constraints::assess_gear(with_design(c, plain.front().x));
  const auto blocking = std::find_if(nearest.constraints.begin(), nearest.constraints.end(),
                                     [](const constraints::ConstraintResult& r) { return r.name == constraints::names::kBlocking; });
  ASSERT_NE(blocking, nearest.constraints.end());
  EXPECT_LT(blocking->margin, 0.02);
  EXPECT_GT(fixes.front().distance, plain.front().distance);
}

TEST(FixRequirements, AFixAskedADrawingToleranceHoldsAtBothEndsOfIt) {
  const model::Case c = flat_chamfer_gear4();
  design::FixRequirements asked;
  const std::size_t chamfer = model::index_of(model::DesignVariable::ChamferAngle);
  asked.tolerances.push_back({chamfer, 0.25});
  const std::vector<design::DesignFix> fixes = design::check_fixes(c, {}, asked);
  ASSERT_FALSE(fixes.empty());
  ASSERT_TRUE(fixes.front().feasible);
  for (const design::DesignFix& f : fixes) {
    if (!f.feasible) continue;
    ASSERT_EQ(f.ends.size(), 2u);
    for (double d : {-0.25, 0.25}) {
      std::vector<double> end = f.x;
      end[chamfer] += d;
      const constraints::GearAssessment a = constraints::assess_gear(with_design(c, end));
      EXPECT_TRUE(a.feasible) << "chamfer " << end[chamfer] << " deg";
    }
  }
  // The untoleranced nearest fix sits on blocking: its lower end (a steeper chamfer factor) fails.
  const std::vector<design::DesignFix> plain = design::check_fixes(c, {});
  ASSERT_TRUE(plain.front().feasible);
  std::vector<double> low = plain.front().x;
  low[chamfer] -= 0.25;
  EXPECT_FALSE(constraints::assess_gear(with_design(c, low)).feasible);
}

TEST(FixRequirements, CornersSpanEveryToleranceBothWays) {
  design::FixRequirements asked;
  asked.tolerances = {{0, 0.1}, {2, 0.5}};
  const std::vector<std::vector<double>> corners = asked.corners({7, 95, 60, 118});
  ASSERT_EQ(corners.size(), 4u);
  EXPECT_EQ(corners[0], (std::vector<double>{6.9, 95, 59.5, 118}));
  EXPECT_EQ(corners[3], (std::vector<double>{7.1, 95, 60.5, 118}));
  EXPECT_EQ(asked.corner_name(1), "cone.angle_deg +0.1 deg, chamfer.angle_deg -0.5 deg");
  EXPECT_TRUE(design::FixRequirements{}.corners({7, 95, 60, 118}).empty());
}

std::string dct6() { return "--case '" + test::bundled_case("dct6.toml").string() + "' "; }

TEST(FixRequirementsCli, CheckSaysWhatWasAskedAndItsJsonCarriesTheEnds) {
  const auto dir = test::scratch_dir("fix_requirements");
  const test::CliResult r = test::run_cli(dct6() + "check --gear 4 --set gears.4.chamfer.angle_deg=55 --fix-margin 2", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("; asked 2.0 % above every required margin)"), std::string::npos) << r.out;
  const test::CliResult j = test::run_cli(dct6() + "--json check --gear 4 --set gears.4.chamfer.angle_deg=55 --tolerance chamfer.angle_deg=+-0.25", dir);
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const nlohmann::json fix = nlohmann::json::parse(j.out).at("gears").at(0).at("fixes").at(0);
  EXPECT_EQ(fix.at("asked").at("tolerances").at(0).at("key"), "chamfer.angle_deg");
  EXPECT_EQ(fix.at("asked").at("tolerances").at(0).at("plus_minus"), 0.25);
  ASSERT_EQ(fix.at("tolerance_ends").size(), 2u);
  for (const nlohmann::json& end : fix.at("tolerance_ends")) EXPECT_TRUE(end.at("feasible").get<bool>()) << end.dump();
}

TEST(FixRequirementsCli, BadRequirementsAreRefusedNamingTheOption) {
  const auto dir = test::scratch_dir("fix_requirements_bad");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--fix-margin nan", "--fix-margin: 'nan' is not a finite number"},
      {"--fix-margin 60", "--fix-margin: 60 is outside the accepted range [0, 50] %"},
      {"--tolerance chamfer.angle_deg=nan", "--tolerance: 'chamfer.angle_deg=nan': give KEY=+-D"},
      {"--tolerance chamfer.angle_deg", "--tolerance: 'chamfer.angle_deg': give KEY=+-D"},
      {"--tolerance chamfer.angle=+-1", "--tolerance: 'chamfer.angle' is not a design variable; give one of 'cone.angle_deg'"},
      {"--tolerance chamfer.angle_deg=+-0", "--tolerance: chamfer.angle_deg: give a finite tolerance above 0 deg"},
      {"--tolerance chamfer.angle_deg=1 --tolerance chamfer.angle_deg=2", "--tolerance: chamfer.angle_deg is given twice"},
      {"--tolerance chamfer.angle_deg=+-30", "--tolerance: chamfer.angle_deg +-30 deg leaves gear 4 no design: its bounds span 20 deg"},
      {"--fix-margin inf", "--fix-margin: 'inf' is not a finite number"},
      {"--fix-margin ''", "--fix-margin: empty value"},
      {"--fix-margin -1", "--fix-margin: -1 is outside the accepted range [0, 50] %"},
      {"--tolerance chamfer.angle_deg=inf", "--tolerance: 'chamfer.angle_deg=inf': give KEY=+-D"},
      {"--tolerance ''", "--tolerance: '': give KEY=+-D"},
      {"--tolerance chamfer.angle_deg=", "--tolerance: 'chamfer.angle_deg=': give KEY=+-D"},
      {"--xlsx ''", "--xlsx: an empty path"},
      {"--xlsx /nonexistent_dir_of_syncopt/x.xlsx", "--xlsx: /nonexistent_dir_of_syncopt is not a directory"},
      {"--xlsx .", "--xlsx: . is a directory"},
      {"--compare-set ''", "--compare-set #1 '': expected key.path=value"},
      {"--compare-set cone.angle_deg", "--compare-set #1 'cone.angle_deg': expected key.path=value"},
      {"--compare-set cone.angle_deg=nan", "--compare-set #1 'cone.angle_deg=nan': cone.angle_deg: value nan is not a finite number"},
      {"--compare-set cone.angle_deg=inf", "--compare-set #1 'cone.angle_deg=inf': cone.angle_deg: value inf is not a finite number"},
      {"--compare-set cone.angle_deg=90", "--compare-set #1 'cone.angle_deg=90': cone.angle_deg"},
      {"--compare-set cone.angle_deg=7 --xlsx x.xlsx", "--xlsx excludes --compare-set"},
  };
  for (const auto& [args, said] : cases) {
    const test::CliResult r = test::run_cli(dct6() + "check --gear 4 " + args, dir);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_NE(r.err.find("syncopt: error: " + said), std::string::npos) << args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << args;
  }
  const test::CliResult sweep = test::run_cli(dct6() + "sweep --param cone.angle_deg --values 7 --xlsx ''", dir);
  EXPECT_EQ(sweep.exit_code, 2);
  EXPECT_NE(sweep.err.find("syncopt: error: --xlsx: an empty path"), std::string::npos) << sweep.err;
  const test::CliResult sweep_dir = test::run_cli(dct6() + "sweep --param cone.angle_deg --values 7 --xlsx .", dir);
  EXPECT_EQ(sweep_dir.exit_code, 2);
  EXPECT_NE(sweep_dir.err.find("syncopt: error: --xlsx: . is a directory"), std::string::npos) << sweep_dir.err;
}

} // namespace
} // namespace syncopt
