// The case loader: bundled cases load, units convert once to SI, a transmission file merges
// shared sections with per-gear tables, and a case survives file -> structs -> file.

#include <gtest/gtest.h>

#include <cmath>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/cases/case_writer.hpp"
#include "syncopt/tests/support/run_cli.hpp"

namespace syncopt::test {
namespace {

using cases::CaseError;
using cases::CaseSet;

const std::string kDefault = bundled_case("paper_4th_gear.toml").string();

TEST(CaseLoader, BundledDefaultConvertsToSi) {
  const CaseSet set = cases::load_case_file(kDefault);
  ASSERT_EQ(set.gears.size(), 1u);
  const model::Case& c = set.gears.front();
  // Hand conversions of Table 1: 7 deg, 95 mm diameter, 120 mm pitch diameter, 20 bar.
  EXPECT_NEAR(c.cone.angle_rad, 7.0 * M_PI / 180.0, 1e-15);
  EXPECT_NEAR(c.cone.mean_radius_m, 0.0475, 1e-15);
  EXPECT_NEAR(c.chamfer.pitch_radius_m, 0.060, 1e-15);
  EXPECT_NEAR(c.actuator.supply_pressure_pa, 2.0e6, 1e-6);
  EXPECT_NEAR(c.oil.temperature_k, 313.15, 1e-12);
  EXPECT_NEAR(c.operating.engine_speed_rad_s, 2000.0 * 2 * M_PI / 60, 1e-12);
  EXPECT_NEAR(c.solver.max_step_s, 1e-3, 1e-18);
  EXPECT_EQ(c.gear.number, 4);
  EXPECT_EQ(c.operating.previous_gear, 5);
  EXPECT_NEAR(c.actuator.design_force_n(), 2.0e6 * M_PI * 0.015 * 0.015 / 4, 1e-9); // derived P_IN A_S
  // Optional keys left out stay "not given": the simulator derives them.
  EXPECT_FALSE(c.operating.initial_slip_rad_s.has_value());
  EXPECT_FALSE(c.operating.alignment_rad.has_value());
  EXPECT_FALSE(c.gear.reflected_inertia_kgm2.has_value());
  // The transmission comes from the base file, cases/dct6.toml.
  ASSERT_EQ(c.transmission.gear_ratios.size(), 6u);
  EXPECT_DOUBLE_EQ(c.transmission.gear_ratios[3], 0.902);
  EXPECT_NEAR(c.transmission.clutch2.open_flow_m3_s, 1e-3 / 60, 1e-15);
  EXPECT_EQ(c.drag.model, model::DragModel::Full);
  EXPECT_EQ(set.default_gear, 4);
}

TEST(CaseLoader, MaxSleeveForceWithinFivePercentIsKept) {
  const CaseSet set = cases::load_case_file(kDefault, {"actuator.max_sleeve_force_n=350"});
  EXPECT_DOUBLE_EQ(set.gears.front().actuator.design_force_n(), 350.0); // the paper's Table 1 F_A
}

TEST(CaseLoader, RoundTripFileStructsFileGivesTheSameCase) {
  const CaseSet first = cases::load_case_file(kDefault);
  const std::string toml = cases::case_to_toml(first.gears.front());
  const CaseSet second = cases::load_case_text(toml, "roundtrip.toml"); // self-contained: no base
  EXPECT_EQ(cases::case_to_json(first.gears.front()), cases::case_to_json(second.gears.front()));
}

TEST(CaseLoader, JsonCarriesTheFileValuesInFileUnits) {
  const nlohmann::json j = cases::case_to_json(cases::load_case_file(kDefault).gears.front());
  EXPECT_NEAR(j["cone"]["mean_diameter_mm"].get<double>(), 95.0, 1e-12);
  EXPECT_NEAR(j["actuator"]["supply_pressure_bar"].get<double>(), 20.0, 1e-12);
  EXPECT_NEAR(j["oil"]["temperature_c"].get<double>(), 40.0, 1e-12);
  EXPECT_NEAR(j["sleeve"]["cone_contact_travel_mm"].get<double>(), 2.0, 1e-12);
  EXPECT_TRUE(j["operating"]["alignment_rad"].is_null());
  // Walther through (35, 40 C) returns its own defining point.
  EXPECT_NEAR(j["derived"]["oil_kinematic_viscosity_mm2_s"].get<double>(), 35.0, 1e-9);
  EXPECT_NEAR(j["derived"]["radius_ratio"].get<double>(), 60.0 / 47.5, 1e-12);
}

// A transmission file: shared sections plus [gears.N] overrides.
std::string transmission_text() {
  std::string text = single_gear_case_text();
  text.replace(text.find("[gear]\nnumber = 4\n"), 18, "[gear]\n");
  text.replace(text.find("previous_gear = 5\n"), 18, "");
  text += R"(
[gears.3]
cone.angle_deg = 6.5
gear.reflected_inertia_kgm2 = 0.024
operating.previous_gear = 4

[gears.4]
operating.previous_gear = 5
)";
  return text;
}

TEST(CaseLoader, GearTablesOverrideSharedSections) {
  const CaseSet set = cases::load_case_text(transmission_text(), "dct.toml");
  ASSERT_EQ(set.gears.size(), 2u);
  EXPECT_EQ(set.gears[0].gear.number, 3);
  EXPECT_EQ(set.gears[1].gear.number, 4);
  EXPECT_NEAR(set.gears[0].cone.angle_rad, 6.5 * M_PI / 180, 1e-15);
  EXPECT_NEAR(set.gears[1].cone.angle_rad, 7.0 * M_PI / 180, 1e-15);
  EXPECT_DOUBLE_EQ(set.gears[0].gear.reflected_inertia_kgm2.value(), 0.024);
  EXPECT_EQ(set.default_gear, 4);
  EXPECT_EQ(&set.gear(3), &set.gears[0]);
  EXPECT_THROW((void)set.gear(6), CaseError);
}

TEST(CaseLoader, SetAppliesToEveryGearAndGearsNToOne) {
  const CaseSet set = cases::load_case_text(transmission_text(), "dct.toml",
                                            {"cone.friction_dynamic=0.09", "gears.3.cone.count=2"});
  EXPECT_DOUBLE_EQ(set.gears[0].cone.friction_dynamic, 0.09);
  EXPECT_DOUBLE_EQ(set.gears[1].cone.friction_dynamic, 0.09);
  EXPECT_EQ(set.gears[0].cone.count, 2);
  EXPECT_EQ(set.gears[1].cone.count, 1);
  // A plain --set beats the gear table it would otherwise lose to.
  const CaseSet angle = cases::load_case_text(transmission_text(), "dct.toml", {"cone.angle_deg=8"});
  EXPECT_NEAR(angle.gears[0].cone.angle_rad, 8.0 * M_PI / 180, 1e-15);
}

TEST(CaseLoader, GearTableNumberMustMatch) {
  std::string text = transmission_text() + "gear.number = 5\n";
  try {
    (void)cases::load_case_text(text, "dct.toml");
    FAIL() << "expected CaseError";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("gears.4.gear.number: must equal the table's gear number 4"), std::string::npos)
        << e.what();
  }
}

TEST(CaseLoader, MissingKeysNameTheGear) {
  std::string text = transmission_text();
  text.replace(text.find("friction_static = 0.11"), 22, "");
  try {
    (void)cases::load_case_text(text, "dct.toml");
    FAIL() << "expected CaseError";
  } catch (const CaseError& e) {
    EXPECT_EQ(e.diagnostics().size(), 2u) << e.what(); // once per gear
    EXPECT_EQ(e.diagnostics()[0].location, "dct.toml: gear 3");
    EXPECT_EQ(e.diagnostics()[0].key, "cone.friction_static");
  }
}

} // namespace
} // namespace syncopt::test
