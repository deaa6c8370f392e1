// The case loader: bundled cases load, units convert once to SI, a transmission file merges
// shared sections with per-gear tables, and a case survives file -> structs -> file.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/cases/case_writer.hpp"
#include "syncopt/report/fixes.hpp"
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

namespace syncopt::test {
namespace {

// A dct6-based transmission with the synchroniser tables `tables` (cases/ is the base's folder).
cases::CaseSet with_synchronisers(const std::string& tables, const std::vector<std::string>& sets = {}) {
  const std::string text = "[case]\nbase = \"dct6.toml\"\n\n" + tables +
                           "\n[gears.1]\noperating.previous_gear = 2\n[gears.2]\noperating.previous_gear = 3\n"
                           "[gears.3]\noperating.previous_gear = 4\n[gears.4]\noperating.previous_gear = 5\n"
                           "[gears.5]\noperating.previous_gear = 6\n[gears.6]\noperating.previous_gear = 5\n";
  return cases::load_case_text(text, (bundled_case("dct6.toml").parent_path() / "sync.toml").string(), sets);
}

std::string refusal(const std::function<void()>& load) {
  try {
    load();
  } catch (const cases::CaseError& e) {
    return e.what();
  }
  return "";
}

TEST(Synchronisers, Dct6sSleevesShareTheirValuesAndEachGearHasOne) {
  const cases::CaseSet set = cases::load_case_file(bundled_case("dct6.toml"));
  ASSERT_EQ(set.synchronisers.size(), 4u);
  EXPECT_EQ(set.synchronisers[1].name, "S24");
  EXPECT_EQ(set.synchronisers[1].gears, (std::vector<int>{2, 4}));
  for (int gear = 1; gear <= 6; ++gear) EXPECT_NE(set.synchroniser_of(gear), nullptr) << gear;
  // A value set on the synchroniser reaches both its sides and no other gear.
  const cases::CaseSet moved = cases::load_case_file(bundled_case("dct6.toml"), {"synchronisers.S24.chamfer.pitch_diameter_mm=116"});
  EXPECT_DOUBLE_EQ(moved.gear(2).chamfer.pitch_radius_m, 0.058);
  EXPECT_DOUBLE_EQ(moved.gear(4).chamfer.pitch_radius_m, 0.058);
  EXPECT_DOUBLE_EQ(moved.gear(3).chamfer.pitch_radius_m, 0.060);
  // The addresses a fix writes its keys to: the shared ones under the synchroniser.
  const cases::KeyAddress at = set.address_of(4);
  EXPECT_EQ(at.prefix("chamfer.pitch_diameter_mm"), "synchronisers.S24.");
  EXPECT_EQ(at.prefix("chamfer.angle_deg"), "gears.4.");
  EXPECT_EQ(at.other_side, 2);
  EXPECT_EQ(set.address_of(5).prefix("chamfer.pitch_diameter_mm"), "gears.5."); // single-sided: its own
  // A fix moving a side's value and a shared one: each where the loader takes it, the shared one noted.
  design::DesignFix fix;
  fix.changes = {{"chamfer.angle_deg", "deg", 60, 62}, {"chamfer.pitch_diameter_mm", "mm", 120, 116}};
  EXPECT_EQ(report::set_line(fix, at), "--set gears.4.chamfer.angle_deg=62 --set synchronisers.S24.chamfer.pitch_diameter_mm=116");
  EXPECT_EQ(report::toml_patch(fix, at), "[gears.4]\nchamfer.angle_deg = 62   # was 60 deg\n[synchronisers.S24]\n"
                                         "chamfer.pitch_diameter_mm = 116   # was 120 mm\n");
  EXPECT_EQ(report::shared_note(fix, at), "synchroniser S24's chamfer.pitch_diameter_mm is gear 2's too: check gear 2 again");
  EXPECT_NO_THROW(cases::load_case_file(bundled_case("dct6.toml"), {"gears.4.chamfer.angle_deg=62", "synchronisers.S24.chamfer.pitch_diameter_mm=116"}));
  fix.changes.pop_back();
  EXPECT_EQ(report::shared_note(fix, at), "");
  // The paper's case is one gear: its base's synchronisers are not its own, and its time stands.
  EXPECT_TRUE(cases::load_case_file(bundled_case("paper_4th_gear.toml")).synchronisers.empty());
}

TEST(Synchronisers, TheLoaderRefusesASleeveAcrossTheHalves) {
  const std::string why = refusal([] { with_synchronisers("[synchronisers.S56]\ngears = [5, 6]\n"); });
  EXPECT_NE(why.find("sync.toml:5:"), std::string::npos) << why;
  EXPECT_NE(why.find("synchronisers.S56.gears"), std::string::npos) << why;
  EXPECT_NE(why.find("gears 5 and 6 are on different input shafts"), std::string::npos) << why;
  EXPECT_EQ(refusal([] { with_synchronisers("[synchronisers.S35]\ngears = [3, 5]\n"); }), ""); // both odd: IS1
}

TEST(Synchronisers, AGearCannotSetWhatItsSleeveShares) {
  // In the gear's own table, and with --set gears.N.: each refused, naming where to set it instead.
  const std::string in_table = refusal([] {
    const std::string text = "[case]\nbase = \"dct6.toml\"\n[synchronisers.S24]\ngears = [2, 4]\n[gears.2]\noperating.previous_gear = 3\n"
                             "[gears.4]\noperating.previous_gear = 5\nchamfer.pitch_diameter_mm = 116.0\n";
    cases::load_case_text(text, (bundled_case("dct6.toml").parent_path() / "sync.toml").string());
  });
  EXPECT_NE(in_table.find("sync.toml:9:"), std::string::npos) << in_table;
  EXPECT_NE(in_table.find("set it in [synchronisers.S24]"), std::string::npos) << in_table;
  const std::string by_set =
      refusal([] { cases::load_case_file(bundled_case("dct6.toml"), {"gears.4.chamfer.pitch_diameter_mm=116"}); });
  EXPECT_NE(by_set.find("--set #1"), std::string::npos) << by_set;
  EXPECT_NE(by_set.find("--set synchronisers.S24.chamfer.pitch_diameter_mm"), std::string::npos) << by_set;
  // A side's own value (its cone, its chamfer angle) stays the gear's.
  EXPECT_DOUBLE_EQ(cases::load_case_file(bundled_case("dct6.toml"), {"gears.4.chamfer.angle_deg=62"}).gear(2).chamfer.angle_rad,
                   60 * model::kRadPerDeg);
}

TEST(Synchronisers, EveryMalformedTableIsRefusedWithItsKey) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"[synchronisers.S13]\ngears = [1, 3]\ncone.angle_deg = 7.5\n", "is not shared by a synchroniser's sides"},
      {"[synchronisers.S13]\ngears = [1, 3]\n[synchronisers.S1]\ngears = [1]\n", "gear 1 is already a side of synchroniser S1"},
      {"[synchronisers.S17]\ngears = [1, 7]\n", "the case has no gear 7"},
      {"[synchronisers.S11]\ngears = [1, 1]\n", "names gear 1 on both sides"},
      {"[synchronisers.S135]\ngears = [1, 3, 5]\n", "1 or 2 gears, got 3"},
      {"[synchronisers.S0]\ngears = []\n", "1 or 2 gears, got 0"},
      {"[synchronisers.Sx]\ngears = [\"one\"]\n", "expected gear numbers 1..10, got \"one\""},
      {"[synchronisers.Sn]\ncone.count = 2\n", "missing: expected the gear of each side"},
      {"[synchronisers]\nS1 = 3\n", "synchronisers.S1: expected a table"},
  };
  for (const auto& entry : bad) { // not a structured binding: clang 14 cannot capture one
    const std::string& tables = entry.first;
    const std::string why = refusal([&] { with_synchronisers(tables); });
    EXPECT_NE(why.find(entry.second), std::string::npos) << tables << "\n" << why;
  }
  const std::string unknown = refusal([] { cases::load_case_file(bundled_case("dct6.toml"), {"synchronisers.S99.sleeve.mass_kg=0.9"}); });
  EXPECT_NE(unknown.find("the case has no synchroniser S99"), std::string::npos) << unknown;
  const std::string per_side = refusal([] { cases::load_case_file(bundled_case("dct6.toml"), {"synchronisers.S24.cone.angle_deg=7"}); });
  EXPECT_NE(per_side.find("is not shared by a synchroniser's sides"), std::string::npos) << per_side;
}

} // namespace
} // namespace syncopt::test

namespace syncopt::test {
namespace {

TEST(Synchronisers, OneSupplyPressureFeedsEachHalf) {
  // Gear 4's own supply differs from gears 2 and 6 on input shaft 2: refused at the --set.
  std::string why = refusal([] { cases::load_case_file(bundled_case("dct6.toml"), {"gears.4.actuator.supply_pressure_bar=25"}); });
  EXPECT_NE(why.find("--set #1"), std::string::npos) << why;
  EXPECT_NE(why.find("gear 4's supply 25 bar differs from gear 2's 20 bar on input shaft 2"), std::string::npos) << why;
  EXPECT_NE(why.find("give gears 2, 6 and 4 the same value"), std::string::npos) << why;
  // The half's gears together, or every gear, are one valve each: accepted.
  const cases::CaseSet half = cases::load_case_file(
      bundled_case("dct6.toml"),
      {"gears.2.actuator.supply_pressure_bar=25", "gears.4.actuator.supply_pressure_bar=25", "gears.6.actuator.supply_pressure_bar=25"});
  EXPECT_DOUBLE_EQ(half.gear(4).actuator.supply_pressure_pa, 25e5);
  EXPECT_DOUBLE_EQ(half.gear(3).actuator.supply_pressure_pa, 20e5);
  EXPECT_NO_THROW(cases::load_case_file(bundled_case("dct6.toml"), {"actuator.supply_pressure_bar=25"}));
  // What a screen of one gear's value sets so the loader takes it: the half's gears for the supply.
  const cases::CaseSet set = cases::load_case_file(bundled_case("dct6.toml"));
  const std::vector<std::string> supply = set.override_prefixes(4, "actuator.supply_pressure_bar");
  EXPECT_EQ(supply, (std::vector<std::string>{"gears.2.", "gears.4.", "gears.6."}));
  EXPECT_EQ(set.override_prefixes(4, "chamfer.pitch_diameter_mm"), (std::vector<std::string>{"synchronisers.S24."}));
  EXPECT_EQ(set.override_prefixes(4, "cone.angle_deg"), (std::vector<std::string>{"gears.4."}));
  std::vector<std::string> sets;
  for (const std::string& prefix : supply) sets.push_back(prefix + "actuator.supply_pressure_bar=15");
  EXPECT_DOUBLE_EQ(cases::load_case_file(bundled_case("dct6.toml"), sets).gear(4).actuator.supply_pressure_pa, 15e5);
  // A single-gear file has one gear: nothing to differ from.
  EXPECT_NO_THROW(cases::load_case_file(bundled_case("paper_4th_gear.toml"), {"gears.4.actuator.supply_pressure_bar=25"}));
}

TEST(Synchronisers, TheVehicleIsSetOncePerTransmission) {
  // A gear's own tyre or life would be ignored (the cycle reads them once): refused where given.
  const std::string by_set = refusal([] { cases::load_case_file(bundled_case("dct6.toml"), {"gears.3.vehicle.life_km=100000"}); });
  EXPECT_NE(by_set.find("--set #1"), std::string::npos) << by_set;
  EXPECT_NE(by_set.find("is the vehicle's, one for the whole transmission"), std::string::npos) << by_set;
  EXPECT_NE(by_set.find("--set vehicle.life_km"), std::string::npos) << by_set;
  const std::string in_table = refusal([] {
    const std::string text = "[case]\nbase = \"dct6.toml\"\n[gears.2]\noperating.previous_gear = 3\n"
                             "[gears.4]\noperating.previous_gear = 5\nvehicle.tyre_rolling_radius_mm = 300.0\n";
    cases::load_case_text(text, (bundled_case("dct6.toml").parent_path() / "vehicle.toml").string());
  });
  EXPECT_NE(in_table.find("vehicle.toml:7:"), std::string::npos) << in_table;
  EXPECT_NE(in_table.find("gears.4.vehicle.tyre_rolling_radius_mm"), std::string::npos) << in_table;
  // The top level and --set vehicle. are the transmission's; a screen of the key sets it there.
  EXPECT_DOUBLE_EQ(*cases::load_case_file(bundled_case("dct6.toml"), {"vehicle.life_km=100000"}).gear(5).vehicle.life_distance_m, 1e8);
  EXPECT_EQ(cases::load_case_file(bundled_case("dct6.toml")).override_prefixes(4, "vehicle.life_km"), (std::vector<std::string>{""}));
  EXPECT_NO_THROW(cases::load_case_file(bundled_case("paper_4th_gear.toml"), {"gears.4.vehicle.life_km=1000"})); // one gear: the top level
}

} // namespace
} // namespace syncopt::test
