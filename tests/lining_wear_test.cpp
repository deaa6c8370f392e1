// Lining life by wear (docs/model.md section 18, (M51)-(M53)) against hand calculations: a single
// cone's reserve and km to wear-out from its friction work, a two-cone stack's split by mu_i R_i,
// linearity in km, and the loader's rules for [lining].
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/constraints/closed_form.hpp"
#include "syncopt/model/drag_torque.hpp"
#include "syncopt/model/engagement.hpp"
#include "syncopt/life/wear.hpp"
#include "syncopt/tests/support/run_cli.hpp"

namespace syncopt {
namespace {

// The paper's gear (single cone, alpha 7 deg, R_C 47.5 mm, w 8 mm) with a carbon-like lining:
// k_E 2e-5 mm^3/J, 0.5 mm coating, 1.0 mm reserve new, 0.2 mm least.
model::Case lined_paper_case(const std::vector<std::string>& more = {}) {
  std::vector<std::string> sets = {"lining.wear_coefficient_mm3_j=2e-5", "lining.coating_thickness_mm=0.5", "lining.reserve_new_mm=1.0",
                                   "lining.reserve_min_mm=0.2"};
  sets.insert(sets.end(), more.begin(), more.end());
  return cases::load_case_file(test::bundled_case("paper_4th_gear.toml"), sets).gears.front();
}

// By hand: A = 2 pi 47.5 x 8 = 2387.61 mm^2, sin 7 deg = 0.121869; at 50 J/km the pair wears
// 2e-5 x 50 / 2387.61 = 4.18829e-7 mm/km deep and uses 4.18829e-7 / 0.121869 = 3.43670e-6 mm/km of
// reserve: the 0.8 mm usable reserve lasts 232,781 km, the 0.5 mm coating 1,193,805 km.
TEST(LiningWear, ASingleConeWearsAsAHandCalculation) {
  const model::Case c = lined_paper_case();
  const std::vector<life::FrictionSurface> s = life::friction_surfaces(c);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_NEAR(s[0].area_m2 * 1e6, 2387.61, 0.01);
  EXPECT_DOUBLE_EQ(s[0].work_share, 1.0);
  const life::WearRates rates = life::wear_rates(c);
  EXPECT_NEAR(rates.depth_m_per_j[0] * 50 * 1e3, 4.18829e-7, 1e-11) << "mm per km at 50 J/km";
  const life::LiningLife l = life::lining_life(c, 50, 250000e3);
  EXPECT_NEAR(l.km_to_reserve, 232781, 1);
  EXPECT_NEAR(l.km_to_coating, 1193805, 1);
  EXPECT_EQ(l.ends_by, life::LifeEnd::Reserve);
  EXPECT_DOUBLE_EQ(l.km_to_wear_out, l.km_to_reserve);
  EXPECT_NEAR(l.energy_j, 50 * 250000, 1e-6);
  EXPECT_NEAR(l.reserve_used_m * 1e3, 3.43670e-6 * 250000, 1e-5) << "0.859 mm over 250,000 km";
  EXPECT_NEAR(l.reserve_left_m, 1.0e-3 - l.reserve_used_m, 1e-15);
  EXPECT_FALSE(l.outlives()) << "the reserve's least is reached at 232,781 km, before 250,000";
  EXPECT_TRUE(life::lining_life(c, 50, 200000e3).outlives());
}

// Every figure is linear in the distance and in the work per km; without work nothing wears.
TEST(LiningWear, TheWearIsLinearInKmAndInWork) {
  const model::Case c = lined_paper_case();
  const life::LiningLife one = life::lining_life(c, 40, 100000e3);
  const life::LiningLife three = life::lining_life(c, 40, 300000e3);
  EXPECT_NEAR(three.reserve_used_m, 3 * one.reserve_used_m, 1e-15);
  EXPECT_NEAR(three.deepest_wear_m, 3 * one.deepest_wear_m, 1e-15);
  EXPECT_DOUBLE_EQ(three.km_to_wear_out, one.km_to_wear_out) << "km to wear-out does not depend on the distance judged";
  const life::LiningLife twice = life::lining_life(c, 80, 100000e3);
  EXPECT_NEAR(twice.reserve_used_m, 2 * one.reserve_used_m, 1e-15);
  EXPECT_NEAR(twice.km_to_wear_out, one.km_to_wear_out / 2, 1e-6);
  const life::LiningLife idle = life::lining_life(c, 0, 100000e3);
  EXPECT_EQ(idle.reserve_used_m, 0.0);
  EXPECT_EQ(idle.km_to_wear_out, std::numeric_limits<double>::infinity());
  EXPECT_TRUE(idle.outlives());
  EXPECT_THROW(life::lining_life(c, std::nan(""), 1e6), std::invalid_argument);
  EXPECT_THROW(life::lining_life(c, -1, 1e6), std::invalid_argument);
  const model::Case bare = cases::load_case_file(test::bundled_case("paper_4th_gear.toml")).gears.front();
  EXPECT_FALSE(bare.lining.given()) << "a case without [lining] judges no life";
  EXPECT_THROW(life::wear_rates(bare), std::invalid_argument);
}

// Two cones about R_C = 50 mm, 4 mm apart: radii 48 and 52 mm take 48 % and 52 % of the work
// (same friction, same force and slip). Their areas go with the radius too, so each wears the
// same depth, k_E W / (2 pi w (48 + 52) mm); the reserve used is both depths over sin(alpha). A
// thinner coating, 0.04 mm (201,062 km at 50 J/km against the reserve's 245,035 km), ends the life before the reserve.
TEST(LiningWear, ATwoConeStackSplitsItsWorkByFrictionTimesRadius) {
  const model::Case c = lined_paper_case({"cone.count=2", "cone.mean_diameter_mm=100", "lining.surface_step_mm=4", "lining.coating_thickness_mm=0.04"});
  const std::vector<life::FrictionSurface> s = life::friction_surfaces(c);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_NEAR(s[0].radius_m, 0.048, 1e-15);
  EXPECT_NEAR(s[1].radius_m, 0.052, 1e-15);
  EXPECT_NEAR(s[0].work_share, 0.48, 1e-12);
  EXPECT_NEAR(s[1].work_share, 0.52, 1e-12);
  const life::WearRates rates = life::wear_rates(c);
  const double by_hand_mm_per_j = 2e-5 / (2 * M_PI * 8 * (48 + 52));
  EXPECT_NEAR(rates.depth_m_per_j[0] * 1e3, by_hand_mm_per_j, 1e-12 * by_hand_mm_per_j);
  EXPECT_NEAR(rates.depth_m_per_j[1] * 1e3, by_hand_mm_per_j, 1e-12 * by_hand_mm_per_j);
  EXPECT_NEAR(rates.reserve_m_per_j * 1e3, 2 * by_hand_mm_per_j / std::sin(7 * M_PI / 180), 1e-9 * by_hand_mm_per_j);
  const life::LiningLife l = life::lining_life(c, 50, 250000e3);
  EXPECT_EQ(l.ends_by, life::LifeEnd::Coating);
  EXPECT_NEAR(l.km_to_coating, 0.04 / (by_hand_mm_per_j * 50), 1e-6 * l.km_to_coating);
  // The stack's torque is unchanged: the radii average R_C, so sum mu R_i = n_c mu R_C.
  EXPECT_NEAR((s[0].radius_m + s[1].radius_m) / 2, c.cone.mean_radius_m, 1e-15);
}

// The loader: [lining] whole or absent, the least reserve below the new, every surface above the
// axis; each refusal names its key.
// (M62) by hand for the paper's gear: the usable 0.8 mm of reserve ends its life (its coating lasts
// 0.5 mm against 0.8 sin 7 deg = 0.0975 mm of depth), so the worn ring sits 0.8 mm deeper: the sleeve
// meets it 0.8 mm later and has 0.8 mm less second free travel; with a rise of 0.1 per mm its static
// friction is 0.11 + 0.1 x 0.0975. A reserve longer than the ring teeth reaches the gear's.
TEST(LiningWear, TheWornDesignSeatsTheRingDeeperByTheReserveUsed) {
  const model::Case c = lined_paper_case({"lining.static_friction_rise_per_mm=0.1"});
  const life::WornDesign w = life::worn_design(c);
  EXPECT_EQ(w.worn.ends_by, life::LifeEnd::Reserve);
  EXPECT_NEAR(w.worn.reserve_used_m, 0.8e-3, 1e-15);
  EXPECT_NEAR(w.worn.deepest_wear_m, 0.8e-3 * std::sin(7 * M_PI / 180), 1e-15);
  EXPECT_NEAR(w.design.sleeve.cone_contact_travel_m, c.sleeve.cone_contact_travel_m + 0.8e-3, 1e-15);
  EXPECT_NEAR(w.design.sleeve.second_free_travel_m, c.sleeve.second_free_travel_m - 0.8e-3, 1e-15);
  EXPECT_NEAR(w.design.cone.friction_static, c.cone.friction_static + 0.1e3 * w.worn.deepest_wear_m, 1e-15);
  EXPECT_FALSE(w.teeth_reached);
  EXPECT_EQ(w.design.cone.angle_rad, c.cone.angle_rad) << "nothing else changes";
  EXPECT_EQ(w.design.sleeve.final_travel_m, c.sleeve.final_travel_m);
  // A coating thinner than the reserve's depth ends the life first, with less of the reserve used.
  const life::WornDesign thin = life::worn_design(lined_paper_case({"lining.coating_thickness_mm=0.05"}));
  EXPECT_EQ(thin.worn.ends_by, life::LifeEnd::Coating);
  EXPECT_NEAR(thin.worn.reserve_used_m, 0.05e-3 / std::sin(7 * M_PI / 180), 1e-15);
  EXPECT_TRUE(life::worn_design(lined_paper_case({"sleeve.second_free_travel_mm=0.5"})).teeth_reached);
}

// (M63) by hand: worn to its least reserve the paper's cone is h = 0.8 sin 7 deg = 0.0974952 mm
// deep; a dynamic friction falling 0.15 per mm gives mu_C - 0.15 h, and 45 deg grooves widen each
// land's semi-width by h tan 45 deg = h. Blocking's T_B / T_C goes with 1 / mu_C, and the wider land
// squeezes its film harder (b^3, (M12)), so the worn sleeve reaches the ring later.
TEST(LiningWear, TheWornConesFrictionAndLandsChangeWithTheDeepestWear) {
  const model::Case c = lined_paper_case({"lining.dynamic_friction_change_per_mm=-0.15", "lining.groove_flank_angle_deg=45"});
  const life::WornDesign w = life::worn_design(c);
  const double h = 0.8e-3 * std::sin(7 * M_PI / 180);
  ASSERT_NEAR(w.worn.deepest_wear_m, h, 1e-15);
  EXPECT_NEAR(w.design.cone.friction_dynamic, c.cone.friction_dynamic - 0.15e3 * h, 1e-15);
  EXPECT_NEAR(w.design.cone.land_semi_width_m, c.cone.land_semi_width_m + h, 1e-15);
  EXPECT_EQ(w.design.cone.friction_static, c.cone.friction_static) << "no static rise given";
  const constraints::ConstraintResult new_blocking = constraints::blocking(c), worn_blocking = constraints::blocking(w.design);
  EXPECT_NEAR(worn_blocking.value / new_blocking.value, c.cone.friction_dynamic / (c.cone.friction_dynamic - 0.15e3 * h), 1e-12);
  EXPECT_LT(worn_blocking.margin, new_blocking.margin);
  // Square grooves (absent) keep the land; the worn sleeve then meets the ring sooner than with the wider land.
  const life::WornDesign square = life::worn_design(lined_paper_case({"lining.dynamic_friction_change_per_mm=-0.15"}));
  EXPECT_EQ(square.design.cone.land_semi_width_m, c.cone.land_semi_width_m);
  auto contact_s = [](const model::Case& shift) {
    const model::EngagementResult r = model::EngagementSimulator(shift, *model::make_shift_drag(shift)).simulate();
    for (const model::PhaseRecord& p : r.phases)
      if (p.phase == model::Phase::Synchronisation) return p.start_s;
    return std::numeric_limits<double>::quiet_NaN();
  };
  EXPECT_GT(contact_s(w.design), contact_s(square.design));
}

TEST(LiningWear, TheLoaderTakesALiningWholeAndInOrder) {
  auto refusal = [](const std::vector<std::string>& sets) {
    try {
      (void)cases::load_case_file(test::bundled_case("paper_4th_gear.toml"), sets);
    } catch (const cases::CaseError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(refusal({"lining.wear_coefficient_mm3_j=2e-5"}).find("go together"), std::string::npos);
  EXPECT_NE(refusal({"lining.surface_step_mm=2"}).find("go together"), std::string::npos);
  const std::vector<std::string> whole = {"lining.wear_coefficient_mm3_j=2e-5", "lining.coating_thickness_mm=0.5", "lining.reserve_new_mm=1.0"};
  std::vector<std::string> crossed = whole;
  crossed.push_back("lining.reserve_min_mm=1.0");
  EXPECT_NE(refusal(crossed).find("lining.reserve_min_mm"), std::string::npos);
  EXPECT_NE(refusal(crossed).find("must be below the new one"), std::string::npos);
  std::vector<std::string> deep = whole;
  deep.insert(deep.end(), {"lining.reserve_min_mm=0.2", "cone.count=3", "lining.surface_step_mm=20", "cone.mean_diameter_mm=30"});
  EXPECT_NE(refusal(deep).find("at or below the axis"), std::string::npos) << refusal(deep);
  EXPECT_NE(refusal({"lining.wear_coefficient_mm3_j=nan"}).find("not a finite number"), std::string::npos);
  EXPECT_NE(refusal({"lining.coating_thickness_mm=0"}).find("outside the accepted range (0, 5] mm"), std::string::npos);
  std::vector<std::string> ok = whole;
  ok.push_back("lining.reserve_min_mm=0.2");
  EXPECT_EQ(refusal(ok), "accepted");
  // The worn dynamic friction, at the coating's depth (0.5 mm) the deepest wear can reach, stays in (0, mu_S].
  std::vector<std::string> slippery = ok;
  slippery.push_back("lining.dynamic_friction_change_per_mm=-0.3");
  EXPECT_NE(refusal(slippery).find("lining.dynamic_friction_change_per_mm: takes the dynamic cone friction to"), std::string::npos) << refusal(slippery);
  std::vector<std::string> grippy = ok;
  grippy.push_back("lining.dynamic_friction_change_per_mm=0.1");
  EXPECT_NE(refusal(grippy).find("at or below the static friction"), std::string::npos) << refusal(grippy);
  grippy.push_back("lining.static_friction_rise_per_mm=0.1");
  EXPECT_EQ(refusal(grippy), "accepted");
}

} // namespace
} // namespace syncopt
