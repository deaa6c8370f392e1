// Issue 40 item 2, cold start: where no geometry in the bounds carries the drag, the drag model's own
// knobs. Each row the table prints is applied here as the user would (`--set KEY=VALUE` through the
// loader, then check's assessment) and must give the row's verdict and the drag it says it removes.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/common/text.hpp"
#include "syncopt/constraints/assessment.hpp"
#include "syncopt/design/drag_knobs.hpp"
#include "syncopt/model/oil.hpp"
#include "syncopt/tests/support/run_cli.hpp"

namespace syncopt {
namespace {

std::vector<std::string> set_words(const design::KnobEffect& e) {
  std::vector<std::string> out;
  for (const design::KnobChange& k : e.changes) out.push_back(k.key + "=" + common::shortest_number(k.to));
  return out;
}

model::Case dct6_at(int gear, double oil_temp_c, const std::vector<std::string>& sets = {}) {
  return constraints::over_drag_map_temperatures(cases::load_case_file(test::bundled_case("dct6.toml"), sets).gear(gear),
                                                 {oil_temp_c + model::kCelsiusToKelvin});
}

TEST(DragKnobs, EachRowAppliedAsSetGivesTheVerdictAndTheDragItSays) {
  // dct6's sixth gear at -10 degC: no geometry carries the 5-6 upshift's drag; the wider K2 pack does.
  const model::Case c = dct6_at(6, -10);
  const constraints::GearAssessment a = constraints::assess_gear(c);
  ASSERT_FALSE(a.feasible);
  ASSERT_FALSE(design::violated_over_bounds(c, a.map).empty()) << "no design in the bounds carries it";
  const design::KnobTable t = design::drag_knob_table(c, a);
  ASSERT_GE(t.rows.size(), 8u) << "eight knobs of dct6's full drag model and the row of all";
  EXPECT_EQ(t.rows.back().what, "every knob above together");
  int passing = 0;
  for (const design::KnobEffect& e : t.rows) {
    const model::Case applied = dct6_at(6, -10, set_words(e));
    // The library's change is the loader's.
    model::Case changed = c;
    for (const design::KnobChange& k : e.changes) changed = design::with_knob(changed, k);
    EXPECT_TRUE(changed.transmission == applied.transmission && changed.oil == applied.oil) << e.what;
    const constraints::GearAssessment with = constraints::assess_gear(applied);
    EXPECT_EQ(with.feasible, e.passes) << e.what;
    passing += e.passes;
    // The drag at the failing point, read off the applied case's own drag map.
    for (const constraints::ConstraintResult& r : with.constraints)
      if (r.name == t.at.constraint && r.worst && r.worst->previous_gear == t.at.at.previous_gear &&
          r.worst->engine_speed_rpm == t.at.at.engine_speed_rpm && r.worst->oil_temp_c == t.at.at.oil_temp_c) {
        EXPECT_NEAR(r.value, e.drag_after_nm, 1e-9) << e.what;
      }
  }
  EXPECT_GE(passing, 2) << "K2's clearance alone and every knob together restore it";
  const auto k2 = std::find_if(t.rows.begin(), t.rows.end(), [](const design::KnobEffect& e) { return e.changes.front().key == "clutch2.clearance_mm"; });
  ASSERT_NE(k2, t.rows.end());
  EXPECT_TRUE(k2->passes);
  EXPECT_NEAR(k2->changes.front().to, 0.3, 1e-12);
}

TEST(DragKnobs, NoTableWithoutAViolatedDragConstraintOrForTheConstantDragModel) {
  const model::Case warm = dct6_at(4, 40);
  EXPECT_TRUE(design::drag_knob_table(warm, constraints::assess_gear(warm)).rows.empty());
  const model::Case constant = dct6_at(4, -20, {"drag.model=constant", "drag.constant_nm=60", "operating.initial_slip_rad_s=100"});
  const constraints::GearAssessment a = constraints::assess_gear(constant);
  ASSERT_FALSE(a.feasible);
  EXPECT_TRUE(design::drag_knob_table(constant, a).rows.empty()) << "a constant drag has no knob of the model's";
}

TEST(DragKnobsCli, CheckPrintsTheTableWhereNoGeometryCarriesTheDragAndItsJsonEqualsIt) {
  const auto dir = test::scratch_dir("drag_knobs");
  const std::string dct6 = "--case '" + test::bundled_case("dct6.toml").string() + "' ";
  const test::CliResult r = test::run_cli(dct6 + "check --gear 6 --oil-temp -10", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("what the drag model's own knobs give at 5-6 upshift"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("pack K2's clearance 50 % wider"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--set clutch2.clearance_mm=0.3"), std::string::npos) << r.out;
  const test::CliResult j = test::run_cli(dct6 + "--json check --gear 6 --oil-temp -10", dir);
  const nlohmann::json knobs = nlohmann::json::parse(j.out).at("gears").at(0).at("drag_knobs");
  const design::KnobTable t = design::drag_knob_table(dct6_at(6, -10), constraints::assess_gear(dct6_at(6, -10)));
  ASSERT_EQ(knobs.at("rows").size(), t.rows.size());
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    EXPECT_EQ(knobs.at("rows")[i].at("passes"), t.rows[i].passes);
    EXPECT_EQ(knobs.at("rows")[i].at("removed_nm").get<double>(), t.rows[i].removed_nm());
  }
  const test::CliResult warm = test::run_cli(dct6 + "--json check --gear 4", dir);
  EXPECT_TRUE(nlohmann::json::parse(warm.out).at("gears").at(0).value("drag_knobs", nlohmann::json()).is_null());
}

} // namespace
} // namespace syncopt
