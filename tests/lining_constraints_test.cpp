// The lining's constraints (docs/model.md (M57)-(M59)): judged only where a case has a lining;
// the worn cone's lock by hand with its gradient; the checked wear is the life command's; a lock
// that only the worn cone breaks fails the design by that name, and both optimisers repair it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/commands/life.hpp"
#include "syncopt/constraints/assessment.hpp"
#include "syncopt/constraints/lining.hpp"
#include "syncopt/constraints/registry.hpp"
#include "syncopt/design/synchroniser_problem.hpp"
#include "syncopt/design/window.hpp"
#include "syncopt/life/burst.hpp"
#include "syncopt/life/wear.hpp"
#include "syncopt/model/drag_torque.hpp"
#include "syncopt/model/engagement.hpp"
#include "syncopt/optim/solve.hpp"
#include "syncopt/tests/support/run_cli.hpp"

namespace syncopt {
namespace {

model::Case lined_gear(int gear, const std::vector<std::string>& overrides = {}) {
  return cases::load_case_file(test::bundled_case("dct6_lined.toml"), overrides).gear(gear);
}

std::vector<std::string> names_for(const model::Case& c) {
  std::vector<std::string> out;
  for (const constraints::ConstraintSpec* s : constraints::constraints_for(c)) out.emplace_back(s->name);
  return out;
}

const constraints::ConstraintResult& named(const std::vector<constraints::ConstraintResult>& all, const std::string& name) {
  auto it = std::find_if(all.begin(), all.end(), [&](const constraints::ConstraintResult& r) { return r.name == name; });
  if (it == all.end()) throw std::runtime_error("no constraint " + name);
  return *it;
}

TEST(LiningConstraints, OnlyALinedCaseIsJudgedByThem) {
  const std::vector<std::string> unlined = {"cone_lock", "blocking", "sync_capacity", "block_out", "indexing",
                                            "geometry",  "package",  "cone_pressure", "thermal"};
  EXPECT_EQ(names_for(cases::load_case_file(test::bundled_case("dct6.toml")).gear(4)), unlined);
  // dct6_lined gives a hot body and a burst, no count per gear: the wear over a life is not judged.
  std::vector<std::string> lined = unlined;
  lined.push_back("cone_lock_end_of_life");
  lined.push_back("ring_temperature");
  EXPECT_EQ(names_for(lined_gear(4)), lined);
  std::vector<std::string> changing = lined;
  changing.insert(changing.end() - 1, "blocking_end_of_life");
  EXPECT_EQ(names_for(lined_gear(4, {"lining.dynamic_friction_change_per_mm=-0.1"})), changing) << "judged where the worn friction changes";
  const std::vector<std::string> counted = {"lining.engagements_per_km=1.5"};
  lined.insert(lined.end() - 1, {"wear_reserve", "coating"});
  EXPECT_EQ(names_for(lined_gear(4, counted)), lined);
  // A lining without its hot body's keys judges no temperature.
  cases::CaseSet bare = cases::load_case_file(test::bundled_case("dct6_lined.toml"), counted);
  model::Case no_body = bare.gear(4);
  no_body.lining.hot_body_heat_capacity_j_k.reset();
  lined.pop_back();
  EXPECT_EQ(names_for(no_body), lined);
}

// Gear 4 is a single cone: h_end = (x_new - x_min) sin(alpha) = 0.8 mm sin 7 deg, so
// mu_worn / sin(alpha) = mu_S / sin(alpha) + rise (x_new - x_min) and its angle derivative is the
// new cone's, -mu_S cos(alpha) / sin^2(alpha).
TEST(LiningConstraints, TheWornLockIsTheHandFormulaAndItsGradient) {
  const model::Case c = lined_gear(4, {"lining.static_friction_rise_per_mm=0.1"});
  const double a = 7 * M_PI / 180, mu = 0.11, limit = 0.95;
  const constraints::ConstraintResult r = constraints::cone_lock_end_of_life(c);
  EXPECT_EQ(r.name, "cone_lock_end_of_life");
  EXPECT_NEAR(r.value, mu / std::sin(a) + 0.1 * 0.8, 1e-12);
  EXPECT_DOUBLE_EQ(r.limit, limit);
  EXPECT_NEAR(r.margin, (limit - r.value) / limit, 1e-15);
  EXPECT_NE(r.detail.find("the reserve at its least"), std::string::npos) << r.detail;
  ASSERT_TRUE(r.gradient);
  const double d_margin_d_alpha = mu * std::cos(a) / (std::sin(a) * std::sin(a)) / limit;
  EXPECT_NEAR((*r.gradient)[model::DesignVariable::ConeAngle], d_margin_d_alpha, 1e-6 * d_margin_d_alpha);
  EXPECT_NEAR((*r.gradient)[model::DesignVariable::ConeRadius], 0, 1e-6) << "one surface: its depth at the end ignores R_C";
  EXPECT_EQ((*r.gradient)[model::DesignVariable::ChamferAngle], 0);
  // Without a rise the worn cone releases as the new one.
  EXPECT_NEAR(constraints::cone_lock_end_of_life(lined_gear(4)).value, constraints::cone_lock(c).value, 1e-15);
  // A coating thinner than 0.8 mm sin 7 deg = 0.0975 mm wears through first and ends the life there.
  const model::Case thin = lined_gear(4, {"lining.static_friction_rise_per_mm=0.1", "lining.coating_thickness_mm=0.05"});
  const constraints::ConstraintResult t = constraints::cone_lock_end_of_life(thin);
  EXPECT_NEAR(t.value, (mu + 0.1 * 0.05) / std::sin(a), 1e-12);
  EXPECT_NE(t.detail.find("the coating worn through"), std::string::npos) << t.detail;
  // A triple cone (gear 1), surfaces 4 mm apart: each one's share and area go with R_i, so all
  // wear alike and the reserve's 0.8 mm of travel is three surfaces' depth over sin(alpha).
  const model::Case triple = lined_gear(1, {"lining.static_friction_rise_per_mm=0.1"});
  const life::WornOut w = life::worn_out(triple);
  EXPECT_NEAR(w.deepest_wear_m, 0.8e-3 * std::sin(a) / 3, 1e-15) << "equal depths: the reserve's travel over three surfaces";
  EXPECT_NEAR(constraints::cone_lock_end_of_life(triple).value, (mu + 0.1e3 * w.deepest_wear_m) / std::sin(a), 1e-12);
}

// One verdict: check's wear_reserve and coating for a gear are the figures `life` prints for it
// without a cycle, and both equal k_E n W L / (A sin(alpha)) by hand.
TEST(LiningConstraints, TheCheckedWearIsTheLifeCommands) {
  const std::vector<std::string> sets = {"lining.engagements_per_km=1.5"};
  const model::Case c = lined_gear(4, sets);
  const constraints::GearAssessment a = constraints::assess_gear(c);
  const constraints::ConstraintResult& reserve = named(a.constraints, "wear_reserve");
  const constraints::ConstraintResult& coat = named(a.constraints, "coating");
  const commands::LifeResult life = commands::life(cases::load_case_file(test::bundled_case("dct6_lined.toml"), sets), {});
  const commands::GearLife& g4 = life.gears.at(3);
  ASSERT_EQ(g4.gear, 4);
  ASSERT_TRUE(g4.lining);
  EXPECT_NEAR(reserve.value, g4.lining->reserve_used_m, 1e-12 * g4.lining->reserve_used_m);
  EXPECT_NEAR(coat.value, g4.lining->deepest_wear_m, 1e-12 * g4.lining->deepest_wear_m);
  const double work_j = a.shifts.front().result.friction_work_j;
  const double area_mm2 = 2 * M_PI * 47.5 * 8;
  const double used_mm = 2e-5 * 1.5 * work_j * 250000 / (area_mm2 * std::sin(7 * M_PI / 180));
  EXPECT_NEAR(reserve.value * 1e3, used_mm, 1e-9 * used_mm);
  EXPECT_DOUBLE_EQ(reserve.limit, 0.8e-3);
  EXPECT_NEAR(coat.value * 1e3, used_mm * std::sin(7 * M_PI / 180), 1e-9 * used_mm);
  EXPECT_DOUBLE_EQ(coat.limit, 0.5e-3);
  ASSERT_TRUE(reserve.worst);
  EXPECT_EQ(reserve.worst->previous_gear, 5);
  // A count that wears the reserve out inside the life fails the design by it.
  const double count_to_fail = 1.5 * 0.8 / used_mm * 1.1;
  const constraints::GearAssessment worn = constraints::assess_gear(lined_gear(4, {"lining.engagements_per_km=" + std::to_string(count_to_fail)}));
  EXPECT_FALSE(worn.feasible);
  EXPECT_NEAR(named(worn.constraints, "wear_reserve").margin, -0.1, 1e-6);
}

// A rig's abuse burst on gear 4 (33.4 J per design shift): a light steel ring side (m c = 20 J/K,
// assumed), h A = 0.5 W/K to the oil (tau = 40 s), 90 % of the heat (a carbon lining's effusivity
// split), steel's effusivity sqrt(50 x 7850 x 460) = 13,437, a 65 degC limit for the test: 60 design
// shifts every 2 s pass it at the shift the hand sum says, and every 60 s they do not.
std::vector<std::string> burst_every(double interval_s) {
  return {"lining.hot_body_heat_capacity_j_k=20", "lining.hot_body_conductance_w_k=0.5", "lining.hot_body_heat_share=0.9",
          "lining.max_temperature_c=65",          "lining.hot_body_effusivity_j_m2_k_s05=13437", "lining.burst_shifts=60",
          "lining.burst_interval_s=" + std::to_string(interval_s)};
}

TEST(LiningConstraints, ABurstThatOverheatsFailsRingTemperatureAtTheShiftItCrosses) {
  const model::Case c = lined_gear(4, burst_every(2));
  const constraints::GearAssessment a = constraints::assess_gear(c);
  const constraints::ConstraintResult& hot = named(a.constraints, "ring_temperature");
  const model::EngagementResult& shift = a.shifts.front().result;
  ASSERT_TRUE(shift.sync_time_s);
  // By hand from the printed shift: heat 0.9 W, flash (M61) at 0.9 W_sync / (A t_sync), the bulk's sum.
  const double oil = 313.15, heat = 0.9 * shift.friction_work_j, area = 2 * M_PI * 47.5e-3 * 8e-3;
  const double q = 0.9 * shift.sync_friction_work_j / (area * *shift.sync_time_s);
  const double flash = 8.0 / 3.0 * q * std::sqrt(*shift.sync_time_s / 2) / (13437 * std::sqrt(M_PI));
  const double r = std::exp(-2.0 / 40);
  int first = 0;
  double peak = 0;
  for (int k = 1; k <= 60; ++k) {
    const double before = oil + heat / 20 * r * (1 - std::pow(r, k - 1)) / (1 - r);
    peak = before + std::max(heat / 20, flash);
    if (!first && peak > 338.15) first = k;
  }
  ASSERT_GT(first, 1) << "the burst must cross within it, not at its first shift";
  EXPECT_NEAR(hot.value, peak - oil, 1e-9 * peak);
  EXPECT_NEAR(hot.limit, 25, 1e-12);
  EXPECT_LT(hot.margin, 0);
  EXPECT_FALSE(a.feasible);
  EXPECT_NE(hot.detail.find("passes it at shift " + std::to_string(first)), std::string::npos) << hot.detail;
  ASSERT_TRUE(hot.worst);
  EXPECT_NE(hot.worst->what.find("burst shift " + std::to_string(first)), std::string::npos) << hot.worst->what;
  // The same burst spaced 60 s apart stays under the limit.
  const constraints::ConstraintResult& spaced = named(constraints::assess_gear(lined_gear(4, burst_every(60))).constraints, "ring_temperature");
  EXPECT_GT(spaced.margin, 0) << spaced.detail;
  EXPECT_EQ(spaced.detail.find("passes"), std::string::npos) << spaced.detail;
  // `life` reports the same burst and margin.
  const commands::LifeResult life = commands::life(cases::load_case_file(test::bundled_case("dct6_lined.toml"), burst_every(2)),
                                                   [] { commands::LifeOptions o; o.duty.cycle = test::bundled_case("cycles/example_cycle.csv"); return o; }());
  const commands::GearLife& g4 = life.gears.at(3);
  ASSERT_TRUE(g4.ring_temperature);
  ASSERT_TRUE(g4.burst);
  EXPECT_DOUBLE_EQ(g4.ring_temperature->margin, hot.margin);
  EXPECT_EQ(g4.burst->temperatures.first_over, first);
}

// (M61) prices a shift's flash as a flux falling linearly to synchronism, from the result's slip
// work and time alone (so check, the optimiser and life need no trace). Against the trace's own
// flux cone_torque x slip / (n_c A) through phase 2, by (M56)'s sum, the estimate on each of
// dct6's design shifts is within 2 % (measured 0.994-0.998, docs/model.md).
TEST(LiningConstraints, TheFallingFluxStandsForTheTracesOwn) {
  for (int gear = 1; gear <= 6; ++gear) {
    const model::Case c = lined_gear(gear, burst_every(2));
    const auto drag = model::make_shift_drag(c);
    model::SimulationOptions traced;
    traced.record_trace = true;
    const model::EngagementResult e = model::EngagementSimulator(c, *drag, traced).simulate();
    ASSERT_TRUE(e.sync_time_s) << gear;
    const double face = c.cone.count * 2 * M_PI * c.cone.mean_radius_m * c.cone.face_width_m;
    std::vector<double> times, flux;
    for (std::size_t i = 0; i + 1 < e.trace.size(); ++i) {
      if (e.trace[i].phase != model::Phase::Synchronisation) continue;
      if (times.empty()) times.push_back(e.trace[i].t_s);
      times.push_back(e.trace[i + 1].t_s);
      flux.push_back(0.9 * std::abs(e.trace[i].cone_torque_nm * e.trace[i].slip_rad_s) / face);
    }
    ASSERT_GT(flux.size(), 10u) << gear;
    const std::vector<double> rise = life::flash_rise_k(times, flux, 13437);
    const double traced_peak = *std::max_element(rise.begin(), rise.end());
    const double estimate = life::design_shift_burst(c, e).flash_k;
    EXPECT_NEAR(estimate / traced_peak, 1, 0.02) << gear << ": " << estimate << " K against " << traced_peak << " K";
  }
}

optim::SolveResult solve(design::SynchroniserProblem& p, optim::Backend backend) {
  optim::SolverOptions o;
  o.backend = backend;
  return optim::solve(p, o);
}

std::vector<std::string> failing_of(const constraints::GearAssessment& a) {
  std::vector<std::string> out;
  for (const constraints::ConstraintResult& r : a.constraints)
    if (!r.satisfied()) out.push_back(r.name);
  return out;
}

// Both optimisers from the case's design: each optimum re-checked feasible with `condition` met;
// their design variables (SI), NLopt's then Ipopt's.
std::vector<std::vector<double>> optima_repairing(const model::Case& c, const std::string& condition) {
  std::vector<std::vector<double>> out;
  design::SynchroniserProblem problem(c, c.cone.count, design::Objective::Design);
  for (optim::Backend backend : {optim::Backend::NLopt, optim::Backend::Ipopt}) {
    const optim::SolveResult r = solve(problem, backend);
    EXPECT_TRUE(r.feasible) << r.message;
    if (!r.feasible) continue;
    const constraints::GearAssessment at = problem.evaluator().recheck(problem.evaluator().evaluate(problem.design(r.x)));
    EXPECT_TRUE(at.feasible) << static_cast<int>(backend);
    EXPECT_GE(named(at.constraints, condition).margin, -1e-6) << static_cast<int>(backend);
    out.emplace_back(r.x.begin(), r.x.end());
  }
  return out;
}

// The test: a static friction that rises 0.1 per mm of wear keeps the new cone's lock
// margin at 5.0 % but breaks the worn one's; both optimisers end with the worn cone releasing.
TEST(LiningConstraints, AWornLockFailsTheDesignAndBothOptimisersRepairIt) {
  const model::Case c = lined_gear(4, {"lining.static_friction_rise_per_mm=0.1"});
  const constraints::GearAssessment a = constraints::assess_gear(c);
  EXPECT_GT(named(a.constraints, "cone_lock").margin, 0.04);
  EXPECT_LT(named(a.constraints, "cone_lock_end_of_life").margin, -0.03);
  EXPECT_FALSE(a.feasible);
  EXPECT_EQ(failing_of(a), std::vector<std::string>{"cone_lock_end_of_life"});
  for (const std::vector<double>& x : optima_repairing(c, "cone_lock_end_of_life")) EXPECT_GT(x[0], 7 * M_PI / 180) << "a larger cone angle releases the worn cone";
}

// (M63): a dynamic friction falling 0.19 per mm of wear keeps the new ring's blocking margin at
// 16.6 % and takes the worn one's below 0; judged only where the lining gives the change, and
// from there both optimisers end with the worn ring blocking.
TEST(LiningConstraints, AWornRingThatUnblocksFailsTheDesignAndBothOptimisersRepairIt) {
  EXPECT_THROW((void)named(constraints::assess_gear(lined_gear(4)).constraints, "blocking_end_of_life"), std::runtime_error)
      << "without the change it would repeat blocking";
  const model::Case c = lined_gear(4, {"lining.dynamic_friction_change_per_mm=-0.19"});
  const constraints::GearAssessment a = constraints::assess_gear(c);
  EXPECT_GT(named(a.constraints, "blocking").margin, 0.15);
  const constraints::ConstraintResult& worn = named(a.constraints, "blocking_end_of_life");
  const double h = life::worn_out(c).deepest_wear_m, mu = c.cone.friction_dynamic;
  EXPECT_NEAR(worn.value, named(a.constraints, "blocking").value * mu / (mu - 0.19e3 * h), 1e-12) << "T_B / T_C goes with 1 / mu_C";
  EXPECT_LT(worn.margin, -0.02);
  EXPECT_EQ(failing_of(a), std::vector<std::string>{"blocking_end_of_life"});
  // Its gradient (central differences) against a one-sided difference of the margin itself.
  for (const model::DesignVariableInfo& v : model::design_variables()) {
    model::Case step = c;
    const double dx = 1e-5 * std::abs(v.si(step));
    v.si(step) += dx;
    const double d = (*worn.gradient)[v.id];
    EXPECT_NEAR(d, (constraints::blocking_end_of_life(step).margin - worn.margin) / dx, 1e-3 * std::abs(d) + 1e-6)
        << v.case_key;
  }
  EXPECT_EQ(optima_repairing(c, "blocking_end_of_life").size(), 2u);
}

// The design window shows where the cone trades torque against life: the worn lock is a vertical
// line at sin(alpha) = mu_S / (1 - m_lock - rise (x_new - x_min)) = 0.11 / (0.95 - 0.08), 7.26374 deg,
// to the right of the new cone's at asin(0.11 / 0.95) = 6.6492 deg (the optimisers' 7.264 deg).
TEST(LiningConstraints, TheWindowDrawsTheWornLockWhereTheHandFormulaPutsIt) {
  design::WindowOptions o;
  o.fine = 41;
  o.coarse = 5;
  o.threads = 2;
  o.markers = false;
  const design::DesignWindow w = design::design_window(lined_gear(4, {"lining.static_friction_rise_per_mm=0.1"}), design::design_variable_index("cone.angle_deg"),
                                                       design::design_variable_index("chamfer.angle_deg"), o);
  const double worn_deg = std::asin(0.11 / (0.95 - 0.1 * 0.8)) * 180 / M_PI, new_deg = std::asin(0.11 / 0.95) * 180 / M_PI;
  EXPECT_NEAR(worn_deg, 7.26374, 1e-5);
  bool found_worn = false, found_new = false;
  for (const design::WindowBoundary& b : w.boundaries) {
    if (b.condition != "cone_lock_end_of_life" && b.condition != "cone_lock") continue;
    ASSERT_EQ(b.lines.size(), 1u) << b.condition;
    EXPECT_FALSE(b.simulated);
    const double at = b.condition == "cone_lock" ? new_deg : worn_deg;
    for (const design::PlanePoint& p : b.lines[0]) EXPECT_NEAR(p[0], at, 1e-6) << b.condition << " at chamfer " << p[1];
    (b.condition == "cone_lock" ? found_new : found_worn) = true;
  }
  EXPECT_TRUE(found_worn);
  EXPECT_TRUE(found_new);
}

// The check's JSON and text name the failing end-of-life lock as they name any constraint.
TEST(LiningConstraints, CheckNamesTheWornLock) {
  const auto dir = test::scratch_dir("lining_check");
  const test::CliResult r = test::run_cli("check --case '" + test::bundled_case("dct6_lined.toml").string() +
                                              "' --gear 4 --set lining.static_friction_rise_per_mm=0.1 --json --strict", dir);
  ASSERT_EQ(r.exit_code, 1) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["feasible"]);
  bool found = false;
  for (const auto& k : j["gears"][0]["constraints"])
    if (k["name"] == "cone_lock_end_of_life") {
      found = true;
      EXPECT_LT(k["margin"].get<double>(), 0);
    }
  EXPECT_TRUE(found) << r.out;
}

} // namespace
} // namespace syncopt
