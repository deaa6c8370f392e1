// The commands as library functions (issue 37): each command's options check themselves, field
// by field, in the library's words; the function returns its typed result, reports progress and
// stops on its token, the same from every front end.

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/commands/assumptions.hpp"
#include "syncopt/commands/calibrate.hpp"
#include "syncopt/commands/check.hpp"
#include "syncopt/commands/compare.hpp"
#include "syncopt/commands/drag_map.hpp"
#include "syncopt/commands/feasibility.hpp"
#include "syncopt/commands/maps.hpp"
#include "syncopt/commands/pareto.hpp"
#include "syncopt/commands/prices.hpp"
#include "syncopt/commands/sensitivity.hpp"
#include "syncopt/commands/simulate.hpp"
#include "syncopt/commands/simulate_batch.hpp"
#include "syncopt/commands/study.hpp"
#include "syncopt/commands/sweep.hpp"
#include "syncopt/commands/whatif.hpp"
#include "syncopt/commands/window.hpp"
#include "syncopt/constraints/assessment.hpp"
#include "syncopt/model/drag_map.hpp"
#include "syncopt/model/drag_torque.hpp"
#include "syncopt/model/oil.hpp"
#include "syncopt/tests/support/run_cli.hpp"

namespace syncopt {
namespace {

// An options struct refuses with `field` named and `words` in its reason.
template <class Options>
void expect_field_refused(const Options& o, const std::string& field, const std::string& words) {
  const std::optional<commands::OptionsError> p = o.problem();
  ASSERT_TRUE(p) << field << ": " << words;
  EXPECT_EQ(p->field(), field);
  EXPECT_NE(p->why().find(words), std::string::npos) << p->why();
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why, p->what());
}


TEST(WhatifCommand, ItsOptionsCheckEachTemperature) {
  commands::WhatifOptions o;
  expect_field_refused(o, "oil_temps_c", "give at least one oil temperature");
  o.oil_temps_c = {40, -20};
  EXPECT_TRUE(o.IsValid(nullptr));
  o.oil_temps_c = {-60};
  expect_field_refused(o, "oil_temps_c", "-60 is outside the accepted range [-50, 150] degC");
  o.oil_temps_c = {std::numeric_limits<double>::quiet_NaN()};
  expect_field_refused(o, "oil_temps_c", "not a finite number");
  o.oil_temps_c = {0.0, -0.0};
  expect_field_refused(o, "oil_temps_c", "element 2 ('-0') repeats element 1 ('0')");
  o.oil_temps_c.clear();
  for (int i = 0; i < 1001; ++i) o.oil_temps_c.push_back(-40 + 0.1 * i);
  expect_field_refused(o, "oil_temps_c", "a list of 1001 values; accepted at most 1000");
  o.oil_temps_c.pop_back();
  EXPECT_TRUE(o.IsValid(nullptr));
}

TEST(WhatifCommand, ReturnsEachGearAtTheNominalFirstAndEachOtherTemperature) {
  const cases::CaseSet set = cases::load_case_file(test::bundled_case("dct6.toml"));
  commands::WhatifOptions o;
  o.gear = 4;
  o.oil_temps_c = {40, -20}; // 40 degC is the nominal: not twice
  std::atomic<std::size_t> calls{0}, last_total{0};
  commands::RunControl run;
  run.progress = [&](std::size_t done, std::size_t total, const std::string& note) {
    ++calls;
    last_total = total;
    if (done > 0) {
      EXPECT_NE(note.find("gear 4 at "), std::string::npos) << note;
    }
  };
  const commands::WhatifResult r = commands::whatif(set, o, run);
  EXPECT_EQ(r.temperatures_c, (std::vector<double>{40, -20}));
  ASSERT_EQ(r.gears.size(), 1u);
  EXPECT_EQ(r.gears[0].gear->gear.number, 4);
  ASSERT_EQ(r.gears[0].by_temperature.size(), 2u);
  EXPECT_TRUE(r.gears[0].by_temperature[0].assessment.feasible);
  EXPECT_FALSE(r.gears[0].by_temperature[1].assessment.feasible); // the cold drag exceeds the cone's capacity
  EXPECT_EQ(calls.load(), 3u); // the start, then each item
  EXPECT_EQ(last_total.load(), 2u);
  EXPECT_TRUE(r.several_gears);
}

TEST(WhatifCommand, StopsOnItsTokenAndRefusesBadOptionsBeforeWork) {
  const cases::CaseSet set = cases::load_case_file(test::bundled_case("paper_4th_gear.toml"));
  commands::WhatifOptions o;
  o.oil_temps_c = {-20};
  parallel::CancelToken token;
  token.cancel();
  commands::RunControl run;
  run.cancel = &token;
  EXPECT_THROW(commands::whatif(set, o, run), parallel::Cancelled);
  o.oil_temps_c = {200};
  EXPECT_THROW(commands::whatif(set, o), commands::OptionsError);
}

TEST(SweepCommand, ItsOptionsCheckTheKeyAndTheValues) {
  commands::SweepOptions o;
  expect_field_refused(o, "param", "give the case key to vary");
  o.param = "cone.angle_deg";
  expect_field_refused(o, "values", "give at least one value of cone.angle_deg");
  o.values = {"7", "8", "7"};
  expect_field_refused(o, "values", "value 3 ('7') repeats value 1");
  o.values.clear();
  for (int i = 0; i < 1001; ++i) o.values.push_back(std::to_string(i));
  expect_field_refused(o, "values", "a list of 1001 values; accepted at most 1000");
  o.values = {"7", "8"};
  EXPECT_TRUE(o.IsValid(nullptr));
}

// Every value is resolved before the first simulation and the first the case refuses, in the
// values' order, is the error whatever the thread count; the points equal single simulations
// (the drag table shared by values that leave the drag alone changes nothing).
TEST(SweepCommand, RefusesTheFirstBadValueInOrderAndSimulatesEachValueAsAlone) {
  const cases::CaseSource source = cases::CaseSource::from_file(test::bundled_case("paper_4th_gear.toml"));
  commands::SweepOptions o;
  o.param = "cone.angle_deg";
  o.values = {"7", "70", "nan", "8"};
  for (int threads : {1, 2}) {
    commands::RunControl run;
    run.threads = threads;
    bool began = false;
    run.progress = [&](std::size_t, std::size_t, const std::string&) { began = true; };
    try {
      commands::sweep(source, {}, o, run);
      ADD_FAILURE() << "70 deg is outside the key's range";
    } catch (const commands::VariantError& e) {
      EXPECT_EQ(e.index, 1u) << threads;
    }
    EXPECT_FALSE(began) << "nothing is simulated before every value is accepted";
  }
  o.values = {"6.5", "7", "9"};
  const commands::SweepResult r = commands::sweep(source, {"oil.temperature_c=20"}, o);
  ASSERT_EQ(r.points.size(), 3u);
  EXPECT_FALSE(r.interrupted);
  EXPECT_EQ(r.param, "cone.angle_deg");
  EXPECT_EQ(r.gear, 4);
  for (std::size_t i = 0; i < 3; ++i) {
    const model::Case c = cases::load_case_file(test::bundled_case("paper_4th_gear.toml"), {"oil.temperature_c=20", "cone.angle_deg=" + o.values[i]})
                              .gear(4);
    const auto drag = model::make_shift_drag(c);
    const model::EngagementResult alone = model::EngagementSimulator(c, *drag, {}).simulate();
    EXPECT_EQ(r.points[i].value, o.values[i]);
    EXPECT_EQ(r.points[i].result.total_time_s, alone.total_time_s) << o.values[i];
    EXPECT_TRUE(r.points[i].result.trace.empty()) << "no trace unless asked";
  }
}

TEST(SweepCommand, KeepsWhatItSimulatedWhenCancelledAndThinsItsTraces) {
  const cases::CaseSource source = cases::CaseSource::from_file(test::bundled_case("paper_4th_gear.toml"));
  commands::SweepOptions o;
  o.param = "cone.angle_deg";
  o.values = {"6", "7", "8", "9"};
  o.trace_samples = 50;
  parallel::CancelToken token;
  commands::RunControl run;
  run.threads = 1;
  run.cancel = &token;
  run.progress = [&](std::size_t done, std::size_t, const std::string&) {
    if (done == 2) token.cancel();
  };
  const commands::SweepResult r = commands::sweep(source, {}, o, run);
  EXPECT_TRUE(r.interrupted);
  ASSERT_EQ(r.points.size(), 2u);
  EXPECT_EQ(r.not_run, (std::vector<std::string>{"8", "9"}));
  for (const commands::SweepPoint& p : r.points) {
    EXPECT_EQ(p.result.trace.size(), 50u);
    EXPECT_EQ(p.result.trace.front().t_s, 0.0);
  }
}

TEST(CheckCommand, ItsOptionsCheckTheTemperatures) {
  commands::CheckOptions o;
  EXPECT_TRUE(o.IsValid(nullptr)) << "no temperature: the case's";
  o.oil_temps_c = {40, 40};
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why, "oil_temps_c: element 2 ('40') repeats element 1 ('40'); give each value once");
  o.oil_temps_c = {151};
  ASSERT_TRUE(o.problem());
  EXPECT_EQ(o.problem()->field(), "oil_temps_c");
  o.oil_temps_c = {40, -20};
  EXPECT_TRUE(o.IsValid(nullptr));
}

// The verdict over the run's temperatures, the scoped gear every output judges, a failing gear's
// fixes and the searches said as they begin; the gears in the case's order.
// The report's evidence is computed for the gears the check scoped, in its order: each gear's
// sensitivities equal design::sensitivity of its scoped case, its window is the default plane on
// the report's grid, and the case's assumed values are those its file marks.
TEST(CheckCommand, TheReportsEvidenceIsComputedForTheScopedGears) {
  const cases::CaseSet set = cases::load_case_file(test::bundled_case("paper_4th_gear.toml"));
  commands::CheckOptions o;
  o.oil_temps_c = {40};
  const commands::CheckResult r = commands::check(set, o);
  ASSERT_EQ(r.gears.size(), 1u);
  commands::RunControl run;
  run.threads = 2;
  const commands::FeasibilityEvidence e = commands::feasibility_evidence(set, r, run);
  ASSERT_EQ(e.sensitivities.size(), 1u);
  ASSERT_EQ(e.windows.size(), 1u);
  const design::GearSensitivity direct =
      design::sensitivity(r.gears[0].scoped, design::Objective::Design, r.gears[0].scoped.requirements.check_alignments);
  EXPECT_EQ(e.sensitivities[0].objective_s, direct.objective_s);
  ASSERT_EQ(e.sensitivities[0].parameters.size(), direct.parameters.size());
  for (std::size_t k = 0; k < direct.parameters.size(); ++k) {
    EXPECT_EQ(e.sensitivities[0].parameters[k].key, direct.parameters[k].key);
    EXPECT_EQ(e.sensitivities[0].parameters[k].d_objective, direct.parameters[k].d_objective);
  }
  EXPECT_EQ(e.windows[0].gear, 4);
  EXPECT_EQ(e.windows[0].x.info->case_key, "cone.angle_deg");
  EXPECT_EQ(e.windows[0].y.info->case_key, "chamfer.angle_deg");
  EXPECT_EQ(e.windows[0].coarse, commands::kReportWindowCoarse);
  EXPECT_EQ(e.assumed.size(), cases::assumed_values_of_file(set.source).size());
  EXPECT_FALSE(e.assumed.empty()) << "the paper's case marks values it assumes";
  parallel::CancelToken cancelled;
  cancelled.cancel();
  run.cancel = &cancelled;
  EXPECT_THROW(commands::feasibility_evidence(set, r, run), parallel::Cancelled);
}

TEST(CheckCommand, JudgesEachGearOverTheRunsTemperaturesAndFixesTheFailingOnes) {
  const cases::CaseSet set = cases::load_case_file(test::bundled_case("dct6.toml"));
  commands::CheckOptions o;
  o.oil_temps_c = {40};
  std::vector<std::string> said;
  commands::RunControl run;
  run.say = [&](const std::string& line) { said.push_back(line); };
  const commands::CheckResult r = commands::check(set, o, run);
  ASSERT_EQ(r.gears.size(), 6u);
  EXPECT_FALSE(r.feasible);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(r.gears[i].scoped.gear.number, static_cast<int>(i) + 1);
    EXPECT_EQ(r.gears[i].scoped.requirements.oil_temperatures_k, (std::vector<double>{40 + model::kCelsiusToKelvin}));
    EXPECT_EQ(r.gears[i].assessment.feasible, i != 0) << "gear 1 blocks out at 6000 rpm";
    EXPECT_EQ(r.gears[i].fixes.empty(), i != 0);
  }
  EXPECT_TRUE(r.gears[0].fixes.front().feasible);
  EXPECT_EQ(said, (std::vector<std::string>{"gear 1 fails; searching its smallest fix..."}));
  EXPECT_EQ(r.scoped_gears().front(), &r.gears.front().scoped);
  o.gear = 4;
  o.oil_temps_c = {-20};
  const commands::CheckResult cold = commands::check(set, o);
  ASSERT_EQ(cold.gears.size(), 1u);
  EXPECT_FALSE(cold.feasible);
  EXPECT_TRUE(cold.gears[0].fixes.empty()) << "proven: no design in the bounds restores gear 4 at -20 degC";
}

TEST(CompareCommand, ItsOptionsCheckTheTemperatures) {
  commands::CompareOptions o;
  EXPECT_TRUE(o.IsValid(nullptr)) << "no temperature: each case's";
  o.oil_temps_c = {200};
  expect_field_refused(o, "oil_temps_c", "200 is outside the accepted range");
}

// Each side is check's own assessment of that case; the changed keys are exactly the override;
// a gear B lacks is refused as the option's when one gear is chosen, as B's case otherwise.
TEST(CompareCommand, EachSideIsItsOwnAssessmentAndTheChangedKeysAreTheOverride) {
  const std::filesystem::path dct6 = test::bundled_case("dct6.toml");
  const cases::CaseSet a = cases::load_case_file(dct6), b = cases::load_case_file(dct6, {"gears.4.cone.angle_deg=6.8"});
  commands::CompareOptions o;
  o.gear = 4;
  std::vector<std::size_t> counts;
  commands::RunControl run;
  run.progress = [&](std::size_t done, std::size_t total, const std::string&) {
    EXPECT_EQ(total, 2u);
    counts.push_back(done);
  };
  const commands::CompareResult r = commands::compare(a, b, o, run);
  EXPECT_EQ(counts, (std::vector<std::size_t>{0, 1, 2}));
  ASSERT_EQ(r.gears.size(), 1u);
  EXPECT_EQ(r.gears[0].gear, 4);
  const constraints::GearAssessment own_b = constraints::assess_gear(b.gear(4));
  EXPECT_EQ(r.gears[0].b.feasible, own_b.feasible);
  ASSERT_TRUE(r.gears[0].b.engagement_time_s && own_b.engagement_time_s);
  EXPECT_EQ(*r.gears[0].b.engagement_time_s, *own_b.engagement_time_s);
  ASSERT_EQ(r.gears[0].b.constraints.size(), own_b.constraints.size());
  for (std::size_t k = 0; k < own_b.constraints.size(); ++k) EXPECT_EQ(r.gears[0].b.constraints[k].margin, own_b.constraints[k].margin);
  ASSERT_EQ(r.gears[0].changed.size(), 1u);
  EXPECT_EQ(r.gears[0].changed[0].key, "cone.angle_deg");
  EXPECT_EQ(r.gears[0].changed[0].b, 6.8);
  EXPECT_NE(r.gears[0].changed[0].a, r.gears[0].changed[0].b);

  const cases::CaseSet one = cases::load_case_file(test::bundled_case("paper_4th_gear.toml"));
  o.gear = std::nullopt;
  EXPECT_THROW((void)commands::compare(a, one, o), cases::CaseError) << "dct6 gear 1 has no counterpart in a one-gear case";
  o.gear = 1;
  try {
    (void)commands::compare(a, one, o);
    ADD_FAILURE() << "gear 1 is not in B";
  } catch (const commands::OptionsError& e) {
    EXPECT_EQ(e.field(), "gear");
    EXPECT_NE(e.why().find("B has no gear 1 (A has it); B has 4"), std::string::npos) << e.why();
  }
}

TEST(PricesCommand, ItsOptionsCheckEachField) {
  commands::PricesOptions o;
  EXPECT_TRUE(o.IsValid(nullptr));
  o.objective = design::Objective::Worst;
  expect_field_refused(o, "objective", "worst is not priced; accepted: design, mean");
  o.objective = design::Objective::Mean;
  o.alignments = 0;
  expect_field_refused(o, "alignments", "0 is outside [1, 64]");
  o.alignments = 65;
  expect_field_refused(o, "alignments", "65 is outside [1, 64]");
  o.alignments = 64;
  o.max_evaluations = 9;
  expect_field_refused(o, "max_evaluations", "9 is outside [10, 100000]");
  o.max_evaluations = 100001;
  expect_field_refused(o, "max_evaluations", "100001 is outside [10, 100000]");
  o.max_evaluations = 10;
  EXPECT_TRUE(o.IsValid(nullptr));
}

TEST(PricesCommand, EachGearsPricesAsTheDesignModuleGivesThem) {
  const cases::CaseSet set = cases::load_case_file(test::bundled_case("paper_4th_gear.toml"));
  commands::PricesOptions o;
  o.max_evaluations = 10;
  const commands::PricesResult r = commands::prices(set, o);
  ASSERT_EQ(r.gears.size(), 1u);
  design::PriceOptions po;
  po.max_evaluations = 10;
  const design::GearPrices own = design::gear_prices(set.gears[0], design::Objective::Design, po);
  EXPECT_EQ(r.gears[0].gear, 4);
  EXPECT_EQ(r.gears[0].feasible, own.feasible);
  EXPECT_EQ(r.gears[0].optimum_s, own.optimum_s);
  ASSERT_EQ(r.gears[0].prices.size(), own.prices.size());
  for (std::size_t i = 0; i < own.prices.size(); ++i) EXPECT_EQ(r.gears[0].prices[i].what, own.prices[i].what);
  parallel::CancelToken token;
  token.cancel();
  commands::RunControl run;
  run.cancel = &token;
  EXPECT_THROW((void)commands::prices(set, o, run), parallel::Cancelled);
}

TEST(AssumptionsCommand, ItsOptionsCheckEachField) {
  commands::AssumptionsOptions o;
  EXPECT_TRUE(o.IsValid(nullptr));
  o.range_pct = 0.05;
  expect_field_refused(o, "range_pct", "0.05 is outside [0.1, 90] %");
  o.range_pct = std::numeric_limits<double>::quiet_NaN();
  expect_field_refused(o, "range_pct", "nan is outside [0.1, 90] %");
  o.range_pct = 90;
  o.ranges = {{"cone.friction_static", 0.1, std::numeric_limits<double>::infinity()}};
  expect_field_refused(o, "ranges", "range 1 (cone.friction_static): give two finite numbers");
  o.ranges = {{"cone.friction_static", 0.1, 0.12}};
  o.alignments = 65;
  expect_field_refused(o, "alignments", "65 is outside [1, 64]");
  o.alignments = 1;
  EXPECT_TRUE(o.IsValid(nullptr));
}

// Every assumed number without a given range is screened over +-range_pct of its value; a given
// range is taken as given.
TEST(AssumptionsCommand, ScreensEachAssumedValueOverItsRange) {
  const std::filesystem::path file = test::bundled_case("paper_4th_gear.toml");
  commands::AssumptionsOptions o;
  o.range_pct = 10;
  o.ranges = {{"actuator.supply_pressure_bar", 18, 21}};
  std::size_t last_done = 0, last_total = 0;
  commands::RunControl run;
  run.progress = [&](std::size_t done, std::size_t total, const std::string&) {
    EXPECT_GE(done, last_done);
    EXPECT_LE(done, total);
    last_done = done, last_total = total;
  };
  const commands::AssumptionsResult r = commands::assumptions(cases::CaseSource::from_file(file), {}, file.string(), o, run);
  EXPECT_EQ(r.relative_range, 0.1);
  EXPECT_EQ(last_done, last_total);
  ASSERT_GT(r.screen.ranked.size(), 20u);
  int given = 0;
  for (const design::ScreenedAssumption& a : r.screen.ranked) {
    if (a.assumed.key == "actuator.supply_pressure_bar") {
      ++given;
      EXPECT_TRUE(a.given_range);
      EXPECT_EQ(a.low, 18);
      EXPECT_EQ(a.high, 21);
      continue;
    }
    if (a.list || a.gears.empty() || !a.gears[0].low.limited_by.empty() || !a.gears[0].high.limited_by.empty()) continue;
    EXPECT_NEAR(a.low, a.value * 0.9, 1e-12 * std::abs(a.value)) << a.assumed.key;
    EXPECT_NEAR(a.high, a.value * 1.1, 1e-12 * std::abs(a.value)) << a.assumed.key;
  }
  EXPECT_EQ(given, 1);
}

TEST(SensitivityCommand, ItsOptionsCheckEachField) {
  commands::SensitivityOptions o;
  EXPECT_TRUE(o.IsValid(nullptr));
  for (int a : {0, 65}) {
    o.alignments = a;
    ASSERT_TRUE(o.problem()) << a;
    EXPECT_EQ(o.problem()->field(), "alignments");
    EXPECT_EQ(o.problem()->why(), std::to_string(a) + " is outside [1, 64]");
  }
  o.alignments = 8;
  for (double step : {std::numeric_limits<double>::quiet_NaN(), 0.1, 1e-7}) {
    o.relative_step = step;
    ASSERT_TRUE(o.problem()) << step;
    EXPECT_EQ(o.problem()->field(), "relative_step");
    EXPECT_NE(o.problem()->why().find("is outside [1e-06, 0.05]"), std::string::npos);
  }
}

// Each gear's sensitivities as design::sensitivity gives them alone, in the case's order.
TEST(SensitivityCommand, EachGearAsItsOwnSensitivity) {
  const cases::CaseSet set = cases::load_case_file(test::bundled_case("dct6.toml"));
  commands::SensitivityOptions o;
  o.gear = 5;
  o.alignments = 2;
  const commands::SensitivityResult r = commands::sensitivity(set, o);
  ASSERT_EQ(r.gears.size(), 1u);
  const design::GearSensitivity alone = design::sensitivity(set.gear(5), design::Objective::Design, 2, 1e-3);
  EXPECT_EQ(r.gears[0].gear, 5);
  EXPECT_EQ(r.gears[0].objective_s, alone.objective_s);
  ASSERT_EQ(r.gears[0].parameters.size(), alone.parameters.size());
  for (std::size_t k = 0; k < alone.parameters.size(); ++k) EXPECT_EQ(r.gears[0].parameters[k].d_objective, alone.parameters[k].d_objective);
}

TEST(WindowCommand, ItsOptionsCheckEachField) {
  commands::WindowOptions o;
  EXPECT_TRUE(o.IsValid(nullptr));
  o.x = "cone.angel_deg";
  expect_field_refused(o, "x", "cone.angel_deg");
  o.x = "cone.angle_deg";
  o.y = "cone_angle_deg"; // the same variable by its name
  expect_field_refused(o, "y", "the two design variables must differ");
  o.y = "chamfer.pitch_diameter_mm";
  o.fine = 4;
  expect_field_refused(o, "fine", "4 is outside [5, 401]");
  o.fine = 81;
  o.coarse = 42;
  expect_field_refused(o, "coarse", "42 is outside [3, 41]");
  o.coarse = 11;
  EXPECT_TRUE(o.IsValid(nullptr));
}

TEST(WindowCommand, EachGearsWindowAsTheDesignModuleDrawsIt) {
  const cases::CaseSet set = cases::load_case_file(test::bundled_case("paper_4th_gear.toml"));
  commands::WindowOptions o;
  o.fine = 21;
  o.coarse = 5;
  o.markers = false;
  const commands::WindowResult r = commands::window(set, o);
  ASSERT_EQ(r.windows.size(), 1u);
  design::WindowOptions w;
  w.fine = 21;
  w.coarse = 5;
  w.markers = false;
  w.solver.max_evaluations = 200;
  const design::DesignWindow alone = design::design_window(set.gear(4), 0, 2, w);
  EXPECT_EQ(r.windows[0].feasible_fraction, alone.feasible_fraction);
  EXPECT_EQ(r.windows[0].boundaries.size(), alone.boundaries.size());
}

TEST(ParetoCommand, ItsOptionsCheckEachField) {
  commands::ParetoOptions o;
  EXPECT_TRUE(o.IsValid(nullptr));
  o.points = 1;
  expect_field_refused(o, "points", "1 is outside [2, 50]");
  o.points = 51;
  expect_field_refused(o, "points", "51 is outside [2, 50]");
  o.points = 10;
  o.alignments = 0;
  expect_field_refused(o, "alignments", "0 is outside [1, 64]");
  o.alignments = 8;
  o.max_evaluations = 9;
  expect_field_refused(o, "max_evaluations", "9 is outside [10, 100000]");
}

// The front as design::pareto_front gives it for the same problem and solver, with the case's
// design beside it; the solves counted from 0 to points + 1.
TEST(ParetoCommand, TheFrontOfTheDesignModuleWithItsBaseline) {
  const cases::CaseSet set = cases::load_case_file(test::bundled_case("paper_4th_gear.toml"));
  commands::ParetoOptions o;
  o.measure = design::Measure::ConeDiameter;
  o.points = 2;
  o.max_evaluations = 30;
  std::vector<std::size_t> counts;
  commands::RunControl run;
  run.threads = 1;
  run.progress = [&](std::size_t done, std::size_t total, const std::string&) {
    EXPECT_EQ(total, 3u);
    if (counts.empty() || counts.back() != done) counts.push_back(done);
  };
  const commands::ParetoResult r = commands::pareto(set, o, run);
  design::SynchroniserProblem problem(set.gear(4), set.gear(4).cone.count, design::Objective::Design, 8);
  optim::SolverOptions solver;
  solver.max_evaluations = 30;
  solver.threads = 1;
  const design::Front alone = design::pareto_front(problem, design::Measure::ConeDiameter, 2, {optim::Backend::NLopt}, solver);
  ASSERT_EQ(r.front.points.size(), alone.points.size());
  for (std::size_t i = 0; i < alone.points.size(); ++i) EXPECT_EQ(r.front.points[i].objective_s, alone.points[i].objective_s);
  EXPECT_EQ(r.baseline_s, problem.start_evaluation().objective_s);
  EXPECT_EQ(r.gear, &set.gear(4));
  EXPECT_EQ(counts, (std::vector<std::size_t>{0, 1, 2, 3}));
}

TEST(DragMapCommand, ItsOptionsCheckEachField) {
  commands::DragMapOptions o;
  EXPECT_TRUE(o.IsValid(nullptr)) << "no temperature: the case's oil";
  o.speeds = 1;
  expect_field_refused(o, "speeds", "1 is outside [");
  o.speeds = 50;
  o.oil_temps_c = {20, 20};
  expect_field_refused(o, "oil_temps_c", "element 2 ('20') repeats element 1 ('20')");
}

// Every selected gear's map as model::drag_map gives it, in the case's order, at the first
// gear's oil when no temperature is given.
TEST(DragMapCommand, EachGearsMapInOrder) {
  const cases::CaseSet set = cases::load_case_file(test::bundled_case("dct6.toml"));
  commands::DragMapOptions o;
  o.speeds = 5;
  const commands::DragMapResult r = commands::drag_map(set, o);
  EXPECT_EQ(r.gears, (std::vector<int>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(r.temperatures_c, (std::vector<double>{set.gear(1).oil.temperature_k - model::kCelsiusToKelvin}));
  std::vector<model::DragMapPoint> alone;
  for (const model::Case& c : set.gears) {
    const auto m = model::drag_map(c, {c.oil.temperature_k}, 5);
    alone.insert(alone.end(), m.begin(), m.end());
  }
  ASSERT_EQ(r.points.size(), alone.size());
  for (std::size_t i = 0; i < alone.size(); ++i) EXPECT_EQ(r.points[i].peak_opposing_nm, alone[i].peak_opposing_nm) << i;
}

TEST(SimulateCommand, ItsOptionsCheckTheAlignment) {
  commands::SimulateOptions o;
  EXPECT_TRUE(o.IsValid(nullptr)) << "no alignment: the case's";
  o.alignment_rad = 7.0;
  expect_field_refused(o, "alignment_rad", "outside the accepted range [-6.3, 6.3] rad");
  o.alignment_rad = std::numeric_limits<double>::quiet_NaN();
  expect_field_refused(o, "alignment_rad", "not a finite number");
  o.alignment_rad = 1e-320; // a subnormal is a number in range
  EXPECT_TRUE(o.IsValid(nullptr));
}

TEST(SimulateCommand, OneEngagementAsTheSimulatorGivesIt) {
  const cases::CaseSet set = cases::load_case_file(test::bundled_case("dct6.toml"));
  commands::SimulateOptions o;
  o.gear = 3;
  o.alignment_rad = 0.01;
  o.record_trace = true;
  const commands::SimulateResult r = commands::simulate(set, o);
  EXPECT_EQ(r.gear, &set.gear(3));
  const auto drag = model::make_shift_drag(set.gear(3));
  model::SimulationOptions sim;
  sim.record_trace = true;
  const model::EngagementResult alone = model::EngagementSimulator(set.gear(3), *drag, sim).simulate(0.01);
  EXPECT_EQ(r.result.total_time_s, alone.total_time_s);
  EXPECT_EQ(r.result.trace.size(), alone.trace.size());
  EXPECT_FALSE(r.result.trace.empty());
}

} // namespace
} // namespace syncopt

namespace syncopt {
namespace {

TEST(BatchCommand, ItsOptionsBoundTheVariants) {
  commands::BatchOptions o;
  EXPECT_TRUE(o.IsValid(nullptr));
  o.variants.resize(commands::kMaxBatchVariants + 1);
  expect_field_refused(o, "variants", "1000001 variants; accepted at most 1000000");
}

// Each variant's engagement is the one simulate gives that variant alone, in order; the first
// variant the case refuses is named by its index before anything is simulated.
TEST(BatchCommand, EachVariantAsSimulatedAloneAndTheFirstRefusedByIndex) {
  const std::filesystem::path file = test::bundled_case("paper_4th_gear.toml");
  const cases::CaseSource source = cases::CaseSource::from_file(file);
  commands::BatchOptions o;
  o.variants = {{"cone.angle_deg=6.5"}, {}, {"actuator.supply_pressure_bar=18"}};
  commands::RunControl run;
  run.threads = 2;
  std::size_t last = 0;
  run.progress = [&](std::size_t done, std::size_t total, const std::string&) {
    EXPECT_EQ(total, 3u);
    last = done;
  };
  const std::vector<commands::BatchItem> items = commands::simulate_batch(source, {"oil.temperature_c=60"}, o, run);
  EXPECT_EQ(last, 3u);
  ASSERT_EQ(items.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    std::vector<std::string> sets{"oil.temperature_c=60"};
    sets.insert(sets.end(), o.variants[i].begin(), o.variants[i].end());
    const commands::SimulateResult alone = commands::simulate(source.resolve(sets), {});
    EXPECT_EQ(items[i].gear, 4);
    EXPECT_EQ(items[i].result.total_time_s, alone.result.total_time_s) << i;
  }
  EXPECT_NE(items[0].result.total_time_s, items[1].result.total_time_s);
  o.variants = {{}, {"cone.angle_deg=70"}, {"cone.angle_deg=80"}};
  try {
    (void)commands::simulate_batch(source, {}, o);
    ADD_FAILURE() << "variant 1 is refused";
  } catch (const commands::VariantError& e) {
    EXPECT_EQ(e.index, 1u);
  }
}

} // namespace
} // namespace syncopt

namespace syncopt {
namespace {

// Every workflow exists once, in the library: no file of the front ends constructs the engagement
// simulator, the design evaluator or an assessment, or runs a computation a command wraps
// (issue 37's done-when, as a test rather than a grep in CI).
TEST(FrontEnds, ConstructNoSimulatorEvaluatorOrAssessment) {
  const std::vector<std::string> computing = {"EngagementSimulator", "DesignEvaluator", "assess_gear", "screen_assumptions",
                                              "gear_prices", "make_shift_drag", "check_fixes", "model::drag_map("};
  int files = 0;
  for (const char* folder : {"apps", "python"})
    for (const auto& entry : std::filesystem::recursive_directory_iterator(std::filesystem::path(SYNCOPT_SOURCE_DIR) / folder)) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".cpp" && ext != ".hpp") continue;
      ++files;
      std::ifstream in(entry.path());
      std::stringstream text;
      text << in.rdbuf();
      for (const std::string& name : computing)
        EXPECT_EQ(text.str().find(name), std::string::npos) << entry.path() << " uses " << name << ": a command's work belongs in commands/";
    }
  EXPECT_GT(files, 15) << "the front ends' sources were not found";
}

} // namespace
} // namespace syncopt

namespace syncopt {
namespace {

// The design point is model.md's closed forms of the chosen gear; each gear's drag map only when
// asked, every gear's points in the case's order.
TEST(MapsCommand, TheDesignPointAndEveryGearsDragMapWhenAsked) {
  const cases::CaseSet set = cases::load_case_file(test::bundled_case("dct6.toml"));
  commands::MapsOptions o;
  EXPECT_TRUE(o.IsValid(nullptr));
  const commands::MapsResult point = commands::maps(set, o);
  EXPECT_EQ(point.gear, &set.gear(set.default_gear));
  EXPECT_TRUE(point.drag_points.empty());
  o.gear = 2;
  o.drag_of_every_gear = true;
  const commands::MapsResult r = commands::maps(set, o);
  const model::Case& g2 = set.gear(2);
  const double mu = g2.cone.friction_dynamic, alpha = g2.cone.angle_rad;
  EXPECT_NEAR(r.radius_ratio, g2.chamfer.pitch_radius_m / g2.cone.mean_radius_m, 1e-15);
  EXPECT_NEAR(r.pi_cone, g2.cone.count * mu / std::sin(alpha), 1e-14) << "Pi_C = n mu_C / sin(alpha), model.md";
  std::size_t expected = 0;
  for (const model::Case& g : set.gears)
    expected += model::drag_map(g, g.requirements.oil_temperatures_k, g.requirements.map_speeds).size();
  EXPECT_EQ(r.drag_points.size(), expected);
}

} // namespace
} // namespace syncopt

namespace syncopt {
namespace {

TEST(CalibrateCommand, ItsOptionsCheckEachField) {
  commands::CalibrateOptions o;
  expect_field_refused(o, "fit", "name at least one case key to fit");
  o.fit = {calibration::parse_fit_key("cone.friction_dynamic")};
  EXPECT_TRUE(o.IsValid(nullptr));
  o.loss_scale = std::numeric_limits<double>::quiet_NaN();
  expect_field_refused(o, "loss_scale", "nan is outside [0.1, 100]");
  o.loss_scale = 100;
  o.max_iterations = 0;
  expect_field_refused(o, "max_iterations", "0 is outside [1, 1000]");
  o.max_iterations = 1000;
  o.max_simulations = 9;
  expect_field_refused(o, "max_simulations", "9 is outside [10, 1000000]");
  o.max_simulations = 1000000;
  EXPECT_TRUE(o.IsValid(nullptr));
}

// validate's verdict is every trace's; calibrate counts iterations up to its cap and tells the
// best point so far after each.
TEST(CalibrateCommand, ValidateJudgesEveryTraceAndCalibrateReportsItsIterations) {
  const std::filesystem::path manifest = std::filesystem::path(SYNCOPT_SOURCE_DIR) / "tests/data/calibration/manifest.toml";
  const cases::CaseSource source = cases::CaseSource::from_file(test::bundled_case("paper_4th_gear.toml"));
  const commands::ValidateResult v = commands::validate(source, {}, manifest);
  ASSERT_FALSE(v.traces.empty());
  bool validated = true, engaged = true;
  for (const auto& t : v.traces) validated = validated && t.validated(), engaged = engaged && t.engaged();
  EXPECT_EQ(v.validated, validated);
  EXPECT_EQ(v.all_engaged, engaged);
  commands::CalibrateOptions o;
  o.fit = {calibration::parse_fit_key("cone.friction_dynamic")};
  o.max_iterations = 3;
  std::size_t last = 0;
  int best_calls = 0;
  commands::RunControl run;
  run.progress = [&](std::size_t done, std::size_t total, const std::string&) {
    EXPECT_EQ(total, 3u);
    EXPECT_LE(done, total);
    last = done;
  };
  const commands::CalibrateResult r = commands::calibrate(source, {}, manifest, o, run, [&](int, const std::vector<double>& best) {
    EXPECT_GE(best.size(), 1u) << "the fitted key first (then the manifest's time offsets)";
    ++best_calls;
  });
  EXPECT_EQ(static_cast<int>(last), r.result.iterations);
  EXPECT_EQ(best_calls, r.result.iterations + 1) << "the start, then each iteration";
  EXPECT_EQ(r.gear, 4);
  ASSERT_GE(r.result.values.size(), 1u);
  EXPECT_EQ(r.result.values[0].key, "cone.friction_dynamic");
}

} // namespace
} // namespace syncopt

namespace syncopt {
namespace {

TEST(StudyAsALibraryCall, ItsOptionsCheckEachField) {
  commands::StudyOptions o;
  expect_field_refused(o, "vary", "give at least one uncertain key");
  o.vary = {study::parse_uncertain_key("cone.friction_dynamic=normal:0.01")};
  EXPECT_TRUE(o.IsValid(nullptr));
  o.samples = 0;
  expect_field_refused(o, "samples", "0 is outside [1, 1000000000]");
  o.samples = study::kMaxSamples + 1;
  expect_field_refused(o, "samples", "1000000001 is outside [1, 1000000000]");
  o.samples = 10;
  o.alignment_rad = 7;
  expect_field_refused(o, "alignment_rad", "outside");
  o.alignment_rad = std::numeric_limits<double>::quiet_NaN();
  expect_field_refused(o, "alignment_rad", "not a finite number");
  o.alignment_rad = 0.1;
  EXPECT_TRUE(o.IsValid(nullptr));
}

// The rows the file holds are the samples planned; a resumed study runs none again and reports
// the rows it found first; the fingerprint carries the identity given.
TEST(StudyAsALibraryCall, RunsThePlanIntoItsFileAndResumesIt) {
  const cases::CaseSet set = cases::load_case_file(test::bundled_case("paper_4th_gear.toml"));
  commands::StudyOptions o;
  o.vary = {study::parse_uncertain_key("cone.friction_dynamic=normal:0.005")};
  o.samples = 12;
  const commands::PlannedStudy planned = commands::plan_study(set, o, {{"syncopt", "test"}, {"case_sha256", "0"}});
  EXPECT_NE(planned.fingerprint.find("case_sha256: 0"), std::string::npos) << planned.fingerprint;
  const std::filesystem::path dir = test::scratch_dir("study_command"), csv = dir / "study.csv";
  std::vector<std::size_t> seen;
  commands::RunControl run;
  run.progress = [&](std::size_t done, std::size_t total, const std::string&) {
    EXPECT_EQ(total, 12u);
    seen.push_back(done);
  };
  const commands::StudyResult first = commands::run_study(planned, csv, false, run);
  EXPECT_EQ(first.ran, 12u);
  EXPECT_EQ(first.summary.samples, 12u);
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.front(), 0u);
  EXPECT_EQ(seen.back(), 12u);
  seen.clear();
  const commands::StudyResult again = commands::run_study(planned, csv, true, run);
  EXPECT_EQ(again.ran, 0u);
  EXPECT_EQ(again.summary.samples, 12u);
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.front(), 12u) << "a resumed study's first report: the rows the file held";
}

} // namespace
} // namespace syncopt
