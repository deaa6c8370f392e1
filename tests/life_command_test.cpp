// `life` (docs/model.md section 18): each gear's km to wear-out is its duty's printed friction
// work per km through the wear law, by hand; the options and files are checked; the CLI's text
// and JSON read one result; the lined dct6 is dct6 with a lining.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/cases/case_writer.hpp"
#include "syncopt/commands/life.hpp"
#include "syncopt/constraints/closed_form.hpp"
#include "syncopt/life/wear.hpp"
#include "syncopt/model/drag_torque.hpp"
#include "syncopt/model/engagement.hpp"
#include "syncopt/tests/support/run_cli.hpp"
#include "syncopt/tests/support/svg_series.hpp"

namespace syncopt {
namespace {

commands::LifeOptions example_cycle() {
  commands::LifeOptions o;
  o.duty.cycle = test::bundled_case("cycles/example_cycle.csv");
  return o;
}

// km to the least reserve = (x_new - x_min) sin(alpha) 2 pi R_C w / (k_E w_km), from the JSON's
// own friction work per km and the case's geometry: 0.8 mm, 7 deg, 8 mm wide, k_E 2e-5 mm^3/J.
TEST(LifeCommand, EachGearsKmToWearOutIsItsPrintedWorkThroughTheWearLaw) {
  const cases::CaseSet set = cases::load_case_file(test::bundled_case("dct6_lined.toml"));
  const commands::LifeResult r = commands::life(set, example_cycle());
  ASSERT_EQ(r.gears.size(), 6u);
  EXPECT_TRUE(r.distance_from_case);
  EXPECT_DOUBLE_EQ(r.distance_m, 250000e3);
  for (const commands::GearLife& g : r.gears) {
    ASSERT_TRUE(g.lining) << g.gear;
    EXPECT_DOUBLE_EQ(g.friction_work_j_per_km, r.duty.gears[static_cast<std::size_t>(g.gear - 1)].friction_work_j_per_km);
    const double r_c_mm = g.gear == 1 ? 50 : g.gear == 6 ? 45 : 47.5;
    const double reserve_mm_per_km = 2e-5 * g.friction_work_j_per_km / (2 * M_PI * r_c_mm * 8 * std::sin(7 * M_PI / 180));
    EXPECT_NEAR(g.lining->km_to_reserve, 0.8 / reserve_mm_per_km, 1e-9 * g.lining->km_to_reserve) << g.gear;
    EXPECT_NEAR(g.lining->reserve_used_m * 1e3, reserve_mm_per_km * 250000, 1e-12) << g.gear;
  }
  ASSERT_TRUE(r.first_worn());
  EXPECT_EQ(r.gears[*r.first_worn()].gear, 1) << "the most work per km on the least reserve per joule";
  // The worn design shift (M62) engages over the same total travel: wear moves the cone contact
  // 0.8 mm later, not the gear's teeth or the end stop.
  for (const commands::GearLife& g : r.gears) {
    ASSERT_TRUE(g.worn_shift) << g.gear;
    EXPECT_EQ(g.worn_shift->outcome, model::Outcome::Engaged) << g.gear;
    const model::Case& c = set.gear(g.gear);
    const model::EngagementResult fresh = model::EngagementSimulator(c, *model::make_shift_drag(c)).simulate();
    EXPECT_NEAR(g.worn_shift->sleeve_travel_m, fresh.sleeve_travel_m, 1e-9) << g.gear;
  }
  EXPECT_FALSE(r.every_lined_gear_outlives());
  // A shorter life: every gear outlives 100,000 km, and the figures scale with it.
  commands::LifeOptions shorter = example_cycle();
  shorter.distance_m = 100000e3;
  const commands::LifeResult s = commands::life(set, shorter);
  EXPECT_FALSE(s.distance_from_case);
  EXPECT_TRUE(s.every_lined_gear_outlives());
  EXPECT_NEAR(s.gears[0].lining->reserve_used_m, r.gears[0].lining->reserve_used_m * 0.4, 1e-15);
}

// (M63): a dynamic friction falling with wear lowers the worn ring's blocking margin by
// mu_C / mu_C,worn in T_B / T_C (both at the low end of the scatter); dct6's gears 3-5, at 16.6 %
// new, unblock early worn where the friction falls 0.19 per mm of the deepest wear.
TEST(LifeCommand, AFrictionFallingWithWearUnblocksTheWornRingByHand) {
  const cases::CaseSet set = cases::load_case_file(test::bundled_case("dct6_lined.toml"), {"lining.dynamic_friction_change_per_mm=-0.19"});
  const commands::LifeResult r = commands::life(set, example_cycle());
  for (const commands::GearLife& g : r.gears) {
    const model::Case& c = set.gear(g.gear);
    ASSERT_TRUE(g.worn_blocking) << g.gear;
    const double h = life::worn_out(c).deepest_wear_m;
    const double mu = c.cone.friction_dynamic;
    EXPECT_NEAR(g.worn_blocking->value, constraints::blocking(c).value * mu / (mu - 0.19e3 * h), 1e-12) << g.gear;
    EXPECT_EQ(g.worn_blocking->satisfied(), g.gear != 3 && g.gear != 4 && g.gear != 5) << g.gear << ": " << g.worn_blocking->margin;
  }
  // Without the key the worn ring blocks as the new one: check's own blocking margin.
  const cases::CaseSet plain = cases::load_case_file(test::bundled_case("dct6_lined.toml"));
  for (const commands::GearLife& g : commands::life(plain, example_cycle()).gears)
    EXPECT_DOUBLE_EQ(g.worn_blocking->margin, constraints::blocking(plain.gear(g.gear)).margin) << g.gear;
}

// Without a cycle each lined gear's lining.engagements_per_km prices every engagement as its
// design shift: the work per km is that count times the simulated shift's cone work.
TEST(LifeCommand, WithoutACycleEachGearsCountIsItsDesignShift) {
  const cases::CaseSet set = cases::load_case_file(test::bundled_case("dct6_lined.toml"), {"lining.engagements_per_km=1.5"});
  const commands::LifeResult r = commands::life(set, {});
  EXPECT_TRUE(r.per_gear_counts);
  for (const commands::GearLife& g : r.gears) {
    const model::Case& c = set.gear(g.gear);
    const auto drag = model::make_shift_drag(c);
    const model::EngagementResult e = model::EngagementSimulator(c, *drag).simulate();
    ASSERT_EQ(e.outcome, model::Outcome::Engaged) << g.gear;
    EXPECT_DOUBLE_EQ(g.engagements_per_km, 1.5);
    EXPECT_DOUBLE_EQ(g.friction_work_j_per_km, 1.5 * e.friction_work_j) << g.gear;
    ASSERT_TRUE(g.lining);
    EXPECT_DOUBLE_EQ(g.lining->km_to_wear_out, life::lining_life(c, 1.5 * e.friction_work_j, r.distance_m).km_to_wear_out);
  }
  const cases::CaseSet uncounted = cases::load_case_file(test::bundled_case("dct6_lined.toml"));
  try {
    (void)commands::life(uncounted, {});
    ADD_FAILURE() << "no cycle and no lining.engagements_per_km";
  } catch (const commands::OptionsError& e) {
    EXPECT_NE(std::string(e.what()).find("lining.engagements_per_km"), std::string::npos) << e.what();
  }
  EXPECT_THROW(cases::load_case_file(test::bundled_case("paper_4th_gear.toml"), {"lining.engagements_per_km=1"}), cases::CaseError)
      << "a count alone is no lining";
}

TEST(LifeCommand, ItsOptionsAndCaseAreChecked) {
  commands::LifeOptions o;
  EXPECT_TRUE(o.IsValid(nullptr)) << "no cycle: each gear's own count";
  o.duty.cycle = "a.csv";
  o.duty.counts = "b.csv";
  ASSERT_TRUE(o.problem());
  EXPECT_EQ(o.problem()->field(), "counts");
  o = example_cycle();
  EXPECT_TRUE(o.IsValid(nullptr));
  for (double km : {0.5, 2e7, std::nan("")}) {
    o.distance_m = km * 1e3;
    ASSERT_TRUE(o.problem()) << km;
    EXPECT_EQ(o.problem()->field(), "distance_km");
  }
  const cases::CaseSet bare = cases::load_case_file(test::bundled_case("dct6.toml"));
  try {
    (void)commands::life(bare, example_cycle());
    ADD_FAILURE() << "dct6 has no [lining]";
  } catch (const commands::OptionsError& e) {
    EXPECT_NE(std::string(e.what()).find("no [lining]"), std::string::npos) << e.what();
  }
}

// The lined file repeats dct6's sleeves and gear tables (a base lends no gear tables): each gear
// is dct6's but for the lining and the name.
TEST(LifeCommand, TheLinedDct6IsDct6WithALining) {
  const cases::CaseSet plain = cases::load_case_file(test::bundled_case("dct6.toml"));
  const cases::CaseSet lined = cases::load_case_file(test::bundled_case("dct6_lined.toml"));
  ASSERT_EQ(lined.gears.size(), plain.gears.size());
  ASSERT_EQ(lined.synchronisers.size(), plain.synchronisers.size());
  for (std::size_t i = 0; i < plain.synchronisers.size(); ++i) {
    EXPECT_EQ(lined.synchronisers[i].name, plain.synchronisers[i].name);
    EXPECT_EQ(lined.synchronisers[i].gears, plain.synchronisers[i].gears);
  }
  for (std::size_t i = 0; i < plain.gears.size(); ++i) {
    model::Case c = lined.gears[i];
    EXPECT_TRUE(c.lining.given());
    c.lining = {};
    c.name = plain.gears[i].name;
    EXPECT_EQ(cases::case_to_toml(c), cases::case_to_toml(plain.gears[i])) << "gear " << i + 1;
  }
}

// The command line: text and JSON of one result, --out's files, --km and the input refused in
// the command line's words (exit 2, nothing written).
TEST(LifeCli, PrintsTheTableAndJsonAndRefusesBadInput) {
  const std::filesystem::path dir = test::scratch_dir("life_cli");
  const std::string lined = "--case '" + test::bundled_case("dct6_lined.toml").string() + "' ";
  const std::string cycle = "--cycle '" + test::bundled_case("cycles/example_cycle.csv").string() + "' ";
  const test::CliResult text = test::run_cli("life " + lined + cycle, dir);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("gear 1 wears out first"), std::string::npos) << text.out;
  const test::CliResult json = test::run_cli("life --json " + lined + cycle + "--out '" + (dir / "out").string() + "'", dir);
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const nlohmann::json j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j["first_worn_gear"].get<int>(), 1);
  EXPECT_FALSE(j["every_lined_gear_outlives"].get<bool>());
  ASSERT_EQ(j["gears"].size(), 6u);
  char km[32];
  std::snprintf(km, sizeof km, "%.0f", j["gears"][0]["km_to_wear_out"].get<double>());
  EXPECT_NE(text.out.find(std::string("at ") + km + " km"), std::string::npos) << km << "\n" << text.out;
  EXPECT_EQ(j["gears"][0]["surfaces"].size(), 3u) << "gear 1's triple cone";
  for (const char* file : {"life.json", "life.txt", "engagements.csv", "burst.csv", "reserve_used.svg", "reserve_used.png", "burst_temperature.svg",
                           "burst_temperature.png"})
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / file)) << file;
  // burst.csv: every gear's 20 shifts of dct6_lined's burst, the JSON's peaks.
  const std::string burst = test::read_text(dir / "out" / "burst.csv");
  EXPECT_EQ(burst.substr(0, burst.find('\n')), "gear,shift,bulk_before_c,bulk_after_c,peak_c,limit_c");
  EXPECT_EQ(std::count(burst.begin(), burst.end(), '\n'), 1 + 6 * 20);
  EXPECT_EQ(j["gears"][0]["burst"]["per_shift"].size(), 20u);
  EXPECT_NEAR(j["gears"][0]["burst"]["peak_c"].get<double>(), j["gears"][0]["burst"]["per_shift"][19]["peak_c"].get<double>(), 1e-12);
  EXPECT_TRUE(j["gears"][0]["ring_temperature"]["satisfied"].get<bool>());
  EXPECT_TRUE(j["gears"][0]["blocking_end_of_life"]["satisfied"].get<bool>());
  // A friction that falls with wear: the worn ring's blocking fails in the text and the JSON alike.
  const test::CliResult slips = test::run_cli("life --json " + lined + cycle + "--set lining.dynamic_friction_change_per_mm=-0.19", dir);
  ASSERT_EQ(slips.exit_code, 0) << slips.err;
  EXPECT_FALSE(nlohmann::json::parse(slips.out)["gears"][2]["blocking_end_of_life"]["satisfied"].get<bool>());
  const test::CliResult slips_text = test::run_cli("life " + lined + cycle + "--set lining.dynamic_friction_change_per_mm=-0.19", dir);
  EXPECT_NE(slips_text.out.find("gear 3's ring, worn to its end of life, unblocks early"), std::string::npos) << slips_text.out;
  EXPECT_NE(slips_text.out.find("UNBLOCKS WORN"), std::string::npos) << slips_text.out;
  const std::string figure = test::read_text(dir / "out" / "burst_temperature.svg");
  EXPECT_NE(figure.find("limit (lining.max_temperature_c)"), std::string::npos);
  EXPECT_EQ(test::svg_series(figure).size(), 6u) << "one line per gear";
  const test::CliResult counted = test::run_cli("life --json " + lined + "--counts '" + test::bundled_case("cycles/example_counts.csv").string() + "' --km 100000", dir);
  ASSERT_EQ(counted.exit_code, 0) << counted.err;
  EXPECT_TRUE(nlohmann::json::parse(counted.out)["every_lined_gear_outlives"].get<bool>());
  for (const std::string bad : {"--km nan", "--km inf", "--km -5", "--km 0", "--km 2e7", "--km ''", "--counts x.csv"}) {
    const test::CliResult r = test::run_cli("life " + lined + cycle + bad + " --out '" + (dir / "bad").string() + "'", dir);
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_NE(r.err.find(bad.substr(0, bad.find(' '))), std::string::npos) << bad << ": " << r.err;
  }
  // Every [lining] key refuses NaN, inf, an empty value and one out of its range, naming the key.
  for (const std::string key : {"lining.wear_coefficient_mm3_j", "lining.coating_thickness_mm", "lining.reserve_new_mm", "lining.reserve_min_mm",
                                "lining.surface_step_mm", "lining.engagements_per_km", "lining.static_friction_rise_per_mm",
                                "lining.dynamic_friction_change_per_mm", "lining.groove_flank_angle_deg",
                                "lining.hot_body_heat_capacity_j_k", "lining.hot_body_conductance_w_k", "lining.hot_body_heat_share",
                                "lining.max_temperature_c", "lining.hot_body_effusivity_j_m2_k_s05", "lining.burst_shifts", "lining.burst_interval_s"})
    for (const std::string value : {"nan", "inf", "''", "-1", "1e9"}) {
      const test::CliResult r = test::run_cli("life " + lined + cycle + "--set " + key + "=" + value + " --out '" + (dir / "bad").string() + "'", dir);
      EXPECT_EQ(r.exit_code, 2) << key << "=" << value;
      EXPECT_NE(r.err.find(key), std::string::npos) << key << "=" << value << ": " << r.err;
    }
  const test::CliResult empty_counts = test::run_cli("duty " + lined + "--counts ''", dir);
  EXPECT_EQ(empty_counts.exit_code, 2);
  EXPECT_NE(empty_counts.err.find("--counts"), std::string::npos) << empty_counts.err;
  const test::CliResult bare = test::run_cli("life --case '" + test::bundled_case("dct6.toml").string() + "' " + cycle, dir);
  EXPECT_EQ(bare.exit_code, 2);
  EXPECT_NE(bare.err.find("--case: the case"), std::string::npos) << bare.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "bad"));
  std::filesystem::remove_all(dir);
}

} // namespace
} // namespace syncopt
