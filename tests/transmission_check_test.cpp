// `check --transmission`: each synchroniser side judged over the cycle's shifts into it (M44),
// the cycle-weighted mean (M45), each synchroniser's verdict from its sides, and the command
// line's refusals.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/commands/check.hpp"
#include "syncopt/commands/transmission_check.hpp"
#include "syncopt/constraints/closed_form.hpp"
#include "syncopt/optim/solve.hpp"
#include "syncopt/design/envelope.hpp"
#include "syncopt/model/oil.hpp"
#include "syncopt/tests/support/run_cli.hpp"

namespace syncopt {
namespace {

commands::TransmissionCheckOptions example_cycle() {
  commands::TransmissionCheckOptions o;
  o.duty.cycle = test::bundled_case("cycles/example_cycle.csv");
  return o;
}

// A trace worked by hand on dct6: at rest 1 is preselected (from neutral: counted, not
// simulated); accelerating in 1st, 2 is preselected (an upshift 1-2); in 2nd, 3 (2-3); in 3rd, 4
// (3-4). Decelerating in 3rd at 40 km/h, 2 is preselected again (the 3-2 downshift). Gear 2's
// envelope then has both directions, half each, at the engine speeds its two engagements met.
TEST(TransmissionCheck, EachSidesEnvelopeIsTheCyclesShiftsIntoIt) {
  const std::filesystem::path dir = test::scratch_dir("transmission_sides");
  test::write_text(dir / "trace.csv",
                   "time_s,gear,vehicle_speed_kmh\n0,0,0\n1,1,0\n2,1,5\n3,1,10\n4,2,15\n5,2,20\n6,3,30\n7,3,40\n8,3,30\n9,3,20\n");
  const cases::CaseSet set = cases::load_case_file(test::bundled_case("dct6.toml"));
  commands::DutyOptions o;
  o.cycle = dir / "trace.csv";
  const commands::DutyResult duty = commands::duty(set, o);
  const model::Transmission& t = set.gears.front().transmission;
  const commands::SideShifts one = commands::side_shifts(t, 1, duty);
  EXPECT_EQ(one.from_neutral, 1);
  EXPECT_EQ(one.simulated(), 0);
  const commands::SideShifts two = commands::side_shifts(t, 2, duty);
  EXPECT_EQ(two.up, 1);
  EXPECT_EQ(two.down, 1);
  EXPECT_EQ(two.other_shift, 0);
  double weight = 0;
  for (double w : two.speed_weights) weight += w;
  EXPECT_EQ(weight, 2.0) << "each engagement in one speed bin";
  const model::Case two_case = commands::with_cycle_envelope(set.gear(2), two, set);
  EXPECT_EQ(two_case.envelope.shifts, model::ShiftSelection::Both);
  EXPECT_DOUBLE_EQ(two_case.envelope.upshift_weight, 0.5);
  EXPECT_EQ(two_case.envelope.engine_speeds_rad_s, two.engine_speeds_rad_s);
  EXPECT_EQ(two_case.envelope.oil_temperatures_k, set.gear(2).envelope.oil_temperatures_k) << "the case's temperatures kept";
  EXPECT_EQ(two_case.envelope.friction, set.gear(2).envelope.friction) << "and its friction corners";
  // Into 2 while 3 drives, decelerating: the even shaft holds 4 (preselected on the way up), so
  // the sleeve crosses from 4 and the downshifts start at 4's engaged position (M47); the
  // upshift into 2 starts at neutral.
  EXPECT_EQ(two.up_crossings, 0);
  EXPECT_EQ(two.down_crossings, 1);
  EXPECT_EQ(two.crossing_from, 4);
  EXPECT_EQ(two_case.envelope.upshift_start, model::ShiftStart{});
  EXPECT_EQ(two_case.envelope.downshift_start.from_gear, 4);
  EXPECT_DOUBLE_EQ(two_case.envelope.downshift_start.travel_m, -constraints::sleeve_travel_m(set.gear(4)));
  for (const design::EnvelopePoint& p : design::envelope_points(two_case)) {
    EXPECT_EQ(p.start, p.upshift ? model::ShiftStart{} : two_case.envelope.downshift_start) << p.label();
    EXPECT_EQ(design::case_at(two_case, p).sleeve.start_travel_m, p.start.travel_m);
    if (!p.upshift) {
      EXPECT_NE(p.label().find("across from gear 4"), std::string::npos) << p.label();
    }
  }
  // Each speed is the mean of its engagements' (M42), to 10 rpm.
  for (double w : two.engine_speeds_rad_s) EXPECT_NEAR(std::fmod(w * model::kRpmPerRadS + 1e-6, 10.0), 0.0, 1e-5);
  const commands::SideShifts four = commands::side_shifts(t, 4, duty);
  EXPECT_EQ(four.up, 1);
  EXPECT_EQ(four.down, 0);
  EXPECT_EQ(commands::with_cycle_envelope(set.gear(4), four, set).envelope.shifts, model::ShiftSelection::Up);
  EXPECT_EQ(commands::with_cycle_envelope(set.gear(1), one, set).envelope, set.gear(1).envelope) << "a side the cycle never simulates keeps its envelope";
  std::filesystem::remove_all(dir);
}

// On dct6 and the example cycle: the weights are the sides' shares of the simulated engagements,
// the mean is (M45) over them, each side's cell means are its points', a side's constraints are
// check's own (the design shift and drag map are the same), and a synchroniser's verdict is its
// sides'.
TEST(TransmissionCheck, TheVerdictIsTheSidesAndTheMeanIsWeightedByTheCycle) {
  const cases::CaseSet set = cases::load_case_file(test::bundled_case("dct6.toml"));
  const commands::TransmissionCheckResult r = commands::check_transmission(set, example_cycle());
  ASSERT_EQ(r.sides.size(), 6u);
  const commands::CheckResult per_gear = commands::check(set, {});
  double weights = 0, mean = 0;
  int simulated = 0;
  for (const commands::TransmissionSide& s : r.sides) simulated += s.shifts.simulated();
  bool all = true;
  for (std::size_t i = 0; i < r.sides.size(); ++i) {
    const commands::TransmissionSide& s = r.sides[i];
    EXPECT_DOUBLE_EQ(s.weight, static_cast<double>(s.shifts.simulated()) / simulated);
    weights += s.weight;
    mean += s.weight * s.mean_time_s();
    all = all && s.assessment.feasible;
    ASSERT_EQ(s.cells.size(), r.temperatures_k.size());
    double total_weight = 0;
    for (const commands::SideCell& c : s.cells) {
      int points = 0;
      for (const design::PointResult& p : s.evaluation.points) points += p.point.oil_temperature_k == c.oil_temperature_k;
      EXPECT_EQ(c.points, points);
      EXPECT_EQ(c.cold, c.oil_temperature_k < *set.gear(s.gear).envelope.cold_below_k);
    }
    for (const design::PointResult& p : s.evaluation.points) total_weight += p.point.weight;
    EXPECT_NEAR(total_weight, 1.0, 1e-12);
    ASSERT_EQ(s.assessment.constraints.size(), per_gear.gears[i].assessment.constraints.size());
    for (std::size_t k = 0; k < s.assessment.constraints.size(); ++k) {
      const auto& a = s.assessment.constraints[k];
      const auto& b = per_gear.gears[i].assessment.constraints[k];
      if (a.name == "thermal") continue; // weighs the cycle's shifts too
      EXPECT_NEAR(a.margin, b.margin, 1e-12) << "gear " << s.gear << " " << a.name;
    }
    if (!per_gear.gears[i].assessment.feasible) {
      EXPECT_FALSE(s.assessment.feasible) << "the cycle adds shifts, never removes check's";
    }
  }
  EXPECT_NEAR(weights, 1.0, 1e-12);
  EXPECT_NEAR(r.mean_time_s, mean, 1e-15);
  EXPECT_EQ(r.feasible, all);
  EXPECT_FALSE(r.feasible) << "dct6's gear 1 fails block_out at 6000 rpm (check says so)";
  ASSERT_EQ(r.synchronisers.size(), 4u);
  EXPECT_EQ(r.synchronisers[0].name, "S13");
  EXPECT_FALSE(r.synchronisers[0].feasible) << "gear 1 is S13's";
  EXPECT_TRUE(r.synchronisers[1].feasible) << "S24: gears 2 and 4 pass";
  EXPECT_EQ(r.synchronisers[1].package_gear, 2) << "gear 2's package is S24's tightest (0.5 %)";
  ASSERT_GE(r.worst_side, 0);
  for (const commands::TransmissionSide& s : r.sides)
    for (const design::PointResult& p : s.evaluation.points) EXPECT_LE(p.slowest_s, r.worst_time_s);
  // The cycle's crossings (duty's) are the sides', and a crossing direction is slower than the
  // same shifts started at neutral (M47): the other side's travel comes first.
  int crossings = 0;
  for (const commands::EngagementLoad& l : r.duty.loads) crossings += l.from_other_side;
  EXPECT_EQ(r.counts().crossing, crossings);
  EXPECT_GT(crossings, 0);
  const commands::TransmissionSide& three = r.sides[2];
  ASSERT_EQ(three.gear, 3);
  ASSERT_EQ(three.scoped.envelope.upshift_start.from_gear, 1) << "into 3 while 2 drives: the odd shaft holds 1";
  model::Case from_neutral = three.scoped;
  from_neutral.envelope.upshift_start = {};
  const design::DesignEvaluation neutral = design::DesignEvaluator(from_neutral, design::Objective::Mean).evaluate(from_neutral);
  EXPECT_GT(three.mean_time_s(), neutral.objective_s);
}

// A case without an envelope has no temperatures, limits or corners to judge a cycle by: refused.
TEST(TransmissionCheck, ACaseWithoutAnEnvelopeIsRefused) {
  std::string text = test::read_text(test::bundled_case("dct6.toml"));
  for (const char* key : {"engine_speeds_rpm = [", "speed_weights = [", "oil_temps_c = [80", "temp_weights = ["}) {
    const std::size_t at = text.find(key);
    ASSERT_NE(at, std::string::npos) << key;
    text.erase(at, text.find('\n', at) - at);
  }
  const cases::CaseSet set = cases::load_case_text(text, "no_envelope_temps.toml");
  EXPECT_THROW(commands::check_transmission(set, example_cycle()), commands::OptionsError);
}

// The command line: the table and the JSON read one result; --transmission needs --cycle and
// takes no --gear, --oil-temp or --compare; a bad cycle is exit 2 with nothing written.
TEST(TransmissionCli, PrintsTheMatrixAndJsonAndRefusesBadInput) {
  const std::filesystem::path dir = test::scratch_dir("transmission_cli");
  const std::string dct6 = "--case '" + test::bundled_case("dct6.toml").string() + "' ";
  const std::string cycle = "--cycle '" + test::bundled_case("cycles/example_cycle.csv").string() + "' ";
  const test::CliResult text = test::run_cli("check --transmission " + dct6 + cycle, dir);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("cycle-weighted mean engagement time"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("S24    gears 2 4: feasible"), std::string::npos) << text.out;
  // --out writes check's whole report besides (about 20 s; minutes under ASan, where the browser
  // test's run is not repeated).
#if defined(__SANITIZE_ADDRESS__)
  const std::string out_dir;
#else
  const std::string out_dir = "--out '" + (dir / "out").string() + "'";
#endif
  const test::CliResult json = test::run_cli("check --transmission --json " + dct6 + cycle + out_dir, dir);
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const nlohmann::json j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j["sides"].size(), 6u);
  EXPECT_FALSE(j["feasible"].get<bool>());
  char mean[32];
  std::snprintf(mean, sizeof mean, "%.1f ms", j["mean_time_ms"].get<double>());
  EXPECT_NE(text.out.find(std::string("engagement time: ") + mean), std::string::npos) << mean << "\n" << text.out;
  if (!out_dir.empty()) {
    for (const char* file : {"transmission.json", "engagements.csv", "report.html", "fig01_transmission.svg"})
      EXPECT_TRUE(std::filesystem::exists(dir / "out" / file)) << file;
  }
  const test::CliResult strict = test::run_cli("check --transmission --strict " + dct6 + cycle, dir);
  EXPECT_EQ(strict.exit_code, 1) << "--strict: an infeasible side fails the run";
  for (const std::string& bad : {"check --transmission " + dct6, "check " + dct6 + cycle, "check --transmission --gear 2 " + dct6 + cycle,
                                "check --transmission --oil-temp 40 " + dct6 + cycle})
    EXPECT_EQ(test::run_cli(bad, dir).exit_code, 2) << bad;
  test::write_text(dir / "gear9.csv", "time_s,gear,vehicle_speed_kmh\n0,1,0\n1,9,5\n");
  const test::CliResult gear9 = test::run_cli("check --transmission " + dct6 + "--cycle '" + (dir / "gear9.csv").string() + "' --out '" +
                                                  (dir / "bad").string() + "'",
                                              dir);
  EXPECT_EQ(gear9.exit_code, 2);
  EXPECT_NE(gear9.err.find("gear9.csv:3:3"), std::string::npos) << gear9.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "bad"));
  std::filesystem::remove_all(dir);
}

// optimise --transmission from the command line: its JSON names 28 variables for dct6 (three per
// side, one spline per synchroniser, a supply per half and a piston per synchroniser, (M48)), the
// actuator's with their case values, a lower bound and both back ends' re-checked answers, and
// the structure never costs more side evaluations than a joint evaluation of every side would;
// options the joint problem has no use for are refused (exit 2).
TEST(TransmissionCli, OptimiseReportsTheJointProblemAndRefusesWhatItDoesNotTake) {
  const std::filesystem::path dir = test::scratch_dir("transmission_optimise_cli");
  const std::string dct6 = "--case '" + test::bundled_case("dct6.toml").string() + "' ";
  const std::string cycle = "--cycle '" + test::bundled_case("cycles/example_cycle.csv").string() + "' ";
  const test::CliResult json = test::run_cli("optimise --transmission --json --objective design --max-evaluations 10 --alignments 1 " + dct6 + cycle, dir);
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const nlohmann::json j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j["variables"].size(), 28u);
  ASSERT_EQ(j["actuator_variables"].size(), 6u);
  EXPECT_EQ(j["actuator_variables"][0]["name"], "input_shaft1.supply_pressure_bar");
  EXPECT_EQ(j["actuator_variables"][0]["case"], 20.0);
  for (const nlohmann::json& a : j["actuator_variables"]) {
    const double nlopt = a["nlopt"].get<double>();
    const bool supply = a["name"].get<std::string>().find("supply") != std::string::npos;
    EXPECT_GE(nlopt, supply ? 15.0 : 12.0) << a.dump();
    EXPECT_LE(nlopt, supply ? 30.0 : 20.0) << a.dump();
  }
  EXPECT_EQ(j["sides"].size(), 6u);
  ASSERT_EQ(j["solves"].size(), 2u);
  for (const nlohmann::json& s : j["solves"]) {
    EXPECT_LE(s["side_evaluations"].get<long>(), s["side_evaluations_without_structure"].get<long>()) << s.dump();
    EXPECT_GT(s["engagements"].get<long>(), 0);
  }
  EXPECT_EQ(j["sides"][0]["synchroniser"], "S13");
  for (const std::string& bad : {"optimise --transmission " + dct6, "optimise " + dct6 + cycle, "optimise --transmission --gear 2 " + dct6 + cycle,
                                 "optimise --transmission --resume " + dct6 + cycle,
                                 "optimise --transmission --cones 4 " + dct6 + cycle})
    EXPECT_EQ(test::run_cli(bad, dir).exit_code, 2) << bad;
  // The actuator's bounds (M48) refuse what no number is, and what is outside their range
  // ((0, 200] bar and mm), naming the key; --cones refuses what is not a count.
  for (const std::string key : {"bounds.supply_pressure_min_bar", "bounds.supply_pressure_max_bar", "bounds.piston_diameter_min_mm",
                                "bounds.piston_diameter_max_mm"})
    for (const std::string value : {"nan", "inf", "-inf", "", "0", "-5", "201", "x"}) {
      const test::CliResult r = test::run_cli("optimise --transmission --objective design " + dct6 + cycle + "--set '" + key + "=" + value + "'", dir);
      EXPECT_EQ(r.exit_code, 2) << key << "=" << value << ": " << r.err;
      EXPECT_NE(r.err.find(key), std::string::npos) << key << "=" << value << ": " << r.err;
    }
  for (const std::string cones : {"0", "nan", "", "1.5"}) {
    const test::CliResult r = test::run_cli("optimise --transmission --objective design " + dct6 + cycle + "--cones '" + cones + "'", dir);
    EXPECT_EQ(r.exit_code, 2) << "--cones " << cones << ": " << r.err;
    EXPECT_NE(r.err.find("cones"), std::string::npos) << r.err;
  }
  std::filesystem::remove_all(dir);
}

// --cones with --transmission: each side's counts are tried alone and the best kept for the joint
// problem. The case's own count is among those tried (deterministic solves), so no side alone is
// worse than without --cones, and each joint answer holds each side's count alone.
TEST(TransmissionCli, ConesAreTriedPerSideAloneAndTheBestHeldJointly) {
  const std::filesystem::path dir = test::scratch_dir("transmission_optimise_cones");
  const std::string dct6 = "--case '" + test::bundled_case("dct6.toml").string() + "' ";
  const std::string cycle = "--cycle '" + test::bundled_case("cycles/example_cycle.csv").string() + "' ";
  const std::string base = "optimise --transmission --json --objective design --solver nlopt --max-evaluations 10 --alignments 1 " + dct6 + cycle;
  const test::CliResult plain = test::run_cli(base, dir), tried = test::run_cli(base + "--cones auto", dir);
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  ASSERT_EQ(tried.exit_code, 0) << tried.err;
  const nlohmann::json p = nlohmann::json::parse(plain.out), t = nlohmann::json::parse(tried.out);
  EXPECT_FALSE(p["cone_counts_enumerated"].get<bool>());
  EXPECT_TRUE(t["cone_counts_enumerated"].get<bool>());
  ASSERT_EQ(p["sides"].size(), t["sides"].size());
  for (std::size_t k = 0; k < t["sides"].size(); ++k) {
    const nlohmann::json &a = p["sides"][k]["alone"], &b = t["sides"][k]["alone"];
    const bool better = optim::better_than(b["feasible"].get<bool>(), b["objective_ms"].get<double>(), a["feasible"].get<bool>(), a["objective_ms"].get<double>());
    const bool same = b["feasible"] == a["feasible"] && b["objective_ms"] == a["objective_ms"];
    EXPECT_TRUE(better || same) << "gear " << t["sides"][k]["gear"] << ": " << b.dump() << " against " << a.dump();
    EXPECT_EQ(t["sides"][k]["joint"]["nlopt"]["design"]["cone_count"], b["design"]["cone_count"]) << "gear " << t["sides"][k]["gear"];
  }
  std::filesystem::remove_all(dir);
}

// --objective worst (M49): one more variable (the epigraph's), the answer is the slowest side's
// re-checked worst point, and the lower bound the slowest side alone.
TEST(TransmissionCli, TheWorstShiftObjectiveIsTheSlowestSideAndItsBoundTheSlowestAlone) {
  const std::filesystem::path dir = test::scratch_dir("transmission_optimise_worst");
  const std::string dct6 = "--case '" + test::bundled_case("dct6.toml").string() + "' ";
  const std::string cycle = "--cycle '" + test::bundled_case("cycles/example_cycle.csv").string() + "' ";
  const test::CliResult json = test::run_cli("optimise --transmission --json --objective worst --solver nlopt --max-evaluations 10 " + dct6 + cycle, dir);
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const nlohmann::json j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j["objective"], "worst");
  ASSERT_EQ(j["variables"].size(), 29u);
  EXPECT_EQ(j["variables"].back(), "worst_time_ms");
  double slowest_joint = 0, slowest_alone = 0;
  bool every_alone_feasible = true;
  for (const nlohmann::json& s : j["sides"]) {
    slowest_joint = std::max(slowest_joint, s["joint"]["nlopt"]["objective_ms"].get<double>());
    slowest_alone = std::max(slowest_alone, s["alone"]["objective_ms"].get<double>());
    every_alone_feasible = every_alone_feasible && s["alone"]["feasible"].get<bool>();
  }
  ASSERT_EQ(j["solves"].size(), 1u);
  EXPECT_DOUBLE_EQ(j["solves"][0]["objective_ms"].get<double>(), slowest_joint);
  if (every_alone_feasible) {
    ASSERT_TRUE(j["lower_bound_ms"].is_number());
    EXPECT_NEAR(j["lower_bound_ms"].get<double>(), slowest_alone, 1e-9 * slowest_alone) << "the slowest side alone";
  } else {
    EXPECT_TRUE(j["lower_bound_ms"].is_null());
  }
  std::filesystem::remove_all(dir);
}

} // namespace
} // namespace syncopt
