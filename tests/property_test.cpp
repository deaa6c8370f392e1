// Properties over random valid designs and operating points (issue 9): seeded, at least 10,000
// engagements (SYNCOPT_PROPERTY_ENGAGEMENTS sets the count; the ASan preset runs fewer, a long
// run more). Designs across the case bounds, cone counts 1-3, frictions across their scatter,
// oil -30..120 degC, engine speeds idle..max, both shifts into the gear, random alignments.
// Every run ends in a named outcome within its budget; every number is finite or "not given";
// phases tile the run; friction work is non-negative; synchronisation balances energy; more
// supply pressure never lengthens synchronisation; more opposing drag never shortens it.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <mutex>
#include <random>
#include <thread>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/model/dct_drag.hpp"
#include "syncopt/model/drag_torque.hpp"
#include "syncopt/model/engagement.hpp"
#include "syncopt/model/oil.hpp"
#include "syncopt/tests/support/run_cli.hpp"

namespace syncopt::model {
namespace {

constexpr int kAlignmentsPerPoint = 4;

int engagement_budget() {
  const char* env = std::getenv("SYNCOPT_PROPERTY_ENGAGEMENTS");
  return env ? std::max(100, std::atoi(env)) : 10000;
}

struct Sampler {
  std::mt19937_64 rng;
  double u() { return std::uniform_real_distribution<double>(0.0, 1.0)(rng); }
  double between(double lo, double hi) { return lo + (hi - lo) * u(); }
};

// One random, valid case: a design inside the case's bounds at a random operating point.
Case random_case(const cases::CaseSet& set, Sampler& s) {
  Case c = set.gears[static_cast<std::size_t>(s.u() * static_cast<double>(set.gears.size())) % set.gears.size()];
  const DesignBounds& b = c.bounds;
  c.cone.angle_rad = s.between(b.min(model::DesignVariable::ConeAngle), b.max(model::DesignVariable::ConeAngle));
  c.cone.mean_radius_m = s.between(b.min(model::DesignVariable::ConeRadius), b.max(model::DesignVariable::ConeRadius));
  c.cone.count = 1 + static_cast<int>(3 * s.u()) % 3;
  c.chamfer.angle_rad = s.between(b.min(model::DesignVariable::ChamferAngle), b.max(model::DesignVariable::ChamferAngle));
  const double ratio = s.between(b.radius_ratio_min, b.radius_ratio_max);
  c.chamfer.pitch_radius_m = std::clamp(ratio * c.cone.mean_radius_m, b.min(model::DesignVariable::ChamferRadius), b.max(model::DesignVariable::ChamferRadius));
  const double scatter = c.requirements.friction_scatter;
  c.cone.friction_dynamic *= s.between(1 - scatter, 1 + scatter);
  c.cone.friction_static = c.cone.friction_dynamic + 0.01;
  c.chamfer.friction *= s.between(1 - scatter, 1 + scatter);
  c.oil.temperature_k = s.between(-30, 120) + kCelsiusToKelvin;
  const Transmission& t = c.transmission;
  c.operating.engine_speed_rad_s = s.between(t.idle_engine_speed_rad_s, t.max_engine_speed_rad_s);
  const int gear = c.gear.number, gears = static_cast<int>(t.gear_ratios.size());
  const bool up = (s.u() < 0.5 && gear > 1) || gear == gears; // from the gear below
  c.operating.previous_gear = up ? gear - 1 : gear + 1;
  c.operating.initial_slip_rad_s.reset();
  return c;
}

// Every check of one result; returns "" or what failed.
std::string label(const EngagementResult& r) {
  return r.outcome == Outcome::Engaged ? "engaged" : std::string(name_of(r.outcome)) + "@" + name_of(r.final_phase);
}

std::string check_result(const Case& c, const EngagementResult& r) {
  auto fail = [&](const std::string& what) { return std::string(name_of(r.outcome)) + ": " + what; };
  if (r.outcome == Outcome::SolverFailure) return fail("solver_failure: " + r.cause);
  if (r.outcome != Outcome::Engaged && r.cause.empty()) return fail("a failure without a cause");
  for (double x : {r.end_time_s, r.initial_slip_rad_s, r.peak_p1_pa, r.peak_sleeve_force_n, r.friction_work_j,
                   r.sync_friction_work_j, r.sync_drag_work_j, r.specific_friction_work_j_mm2, r.shift_impulse_ns,
                   r.sleeve_travel_m, r.max_cone_pressure_n_mm2, r.mean_specific_friction_power_w_mm2})
    if (!std::isfinite(x)) return fail("a number that must be finite is not");
  for (const std::optional<double>& x : {r.total_time_s, r.sync_time_s, r.contact_slip_rad_s, r.ring_angle_at_contact_rad,
                                         r.indexing_slip_rad_s, r.second_bump_ratio, r.alignment_rad})
    if (x && !std::isfinite(*x)) return fail("an optional number is absent or finite, not NaN or infinite");
  for (const auto& i : r.impacts)
    if (!std::isfinite(i.energy_loss_j) || i.energy_loss_j < -1e-9) return fail("impact '" + i.what + "' gains energy");
  if (r.friction_work_j < -1e-12) return fail("negative friction work");
  if (r.phases.empty() || r.phases.front().start_s != 0.0) return fail("phases do not start at 0");
  double length = 0;
  for (std::size_t i = 0; i < r.phases.size(); ++i) {
    if (r.phases[i].end_s < r.phases[i].start_s) return fail("a phase ends before it starts");
    if (i && r.phases[i].start_s != r.phases[i - 1].end_s) return fail("a gap between phases");
    length += r.phases[i].end_s - r.phases[i].start_s;
  }
  if (std::abs(length - r.end_time_s) > 1e-9) return fail("phase lengths do not add up to the end time");
  if (r.outcome == Outcome::Engaged && std::abs(r.total_time_s.value() - r.end_time_s) > 1e-12) return fail("total != end time");
  if (r.solver.steps > c.solver.max_steps + 1) return fail("more steps than the budget");
  // Synchronisation: the cone's friction work is the gear's kinetic energy at contact plus the
  // drag's work over the phase (0.5 %, the solver's share at rtol 1e-6 with the real actuator).
  if (given(r.sync_time_s) && r.sync_time_s > 0) {
    const double kinetic = 0.5 * reflected_inertia_kgm2(c) * r.contact_slip_rad_s.value() * r.contact_slip_rad_s.value();
    const double expected = kinetic + r.sync_drag_work_j;
    if (std::abs(r.sync_friction_work_j - expected) > 5e-3 * std::abs(expected) + 1e-6)
      return fail("synchronisation energy balance off: " + std::to_string(r.sync_friction_work_j) + " J against " +
                  std::to_string(expected) + " J");
  }
  return "";
}

TEST(Properties, RandomValidDesignsAndOperatingPoints) {
  const cases::CaseSet set = cases::load_case_file(test::bundled_case("dct6.toml"));
  const int budget = engagement_budget();
  const int points = budget / (kAlignmentsPerPoint + 2);
  std::atomic<int> next{0}, engagements{0};
  std::mutex mutex;
  std::map<std::string, int> outcomes;
  std::vector<std::string> failures;
  int pressure_pairs = 0, drag_pairs = 0;
  auto worker = [&] {
    for (int i = next++; i < points; i = next++) {
      Sampler s{std::mt19937_64(20261215u + static_cast<unsigned>(i))}; // one stream per point: thread-count free
      const Case c = random_case(set, s);
      const auto drag = make_shift_drag(c);
      EngagementSimulator sim(c, *drag);
      const auto prefix = sim.run_to_indexing();
      std::vector<std::string> local;
      std::map<std::string, int> counts;
      EngagementResult first;
      for (int a = 0; a < kAlignmentsPerPoint; ++a) {
        const EngagementResult r = sim.finish(*prefix, s.between(0, 2 * kPi / c.chamfer.teeth));
        if (a == 0) first = r;
        ++counts[label(r)];
        if (const std::string why = check_result(c, r); !why.empty()) local.push_back("point " + std::to_string(i) + ": " + why);
      }
      // More supply pressure never lengthens synchronisation.
      Case stronger = c;
      stronger.actuator.supply_pressure_pa *= 1.1;
      const EngagementResult r_p = EngagementSimulator(stronger, *drag).simulate();
      ++counts[label(r_p)];
      const bool pressure_pair = given(first.sync_time_s) && given(r_p.sync_time_s);
      // 1e-4: the accuracy issue 10 asks of every phase end (solver noise, not physics)
      if (pressure_pair && r_p.sync_time_s > first.sync_time_s.value() * (1 + 1e-4))
        local.push_back("point " + std::to_string(i) + ": 10 % more supply pressure lengthened synchronisation from " +
                        std::to_string(first.sync_time_s.value()) + " to " + std::to_string(r_p.sync_time_s.value()) + " s");
      // More opposing drag never shortens it (the constant design-rule drag, so only its size changes).
      Case rule = c;
      rule.drag.model = DragModel::Constant;
      rule.drag.constant_torque_nm = s.between(0.0, 5.0);
      rule.operating.initial_slip_rad_s = drag->equilibrium_slip_rad_s().value_or(-80.0);
      Case more = rule;
      more.drag.constant_torque_nm += 0.5;
      const auto rule_drag = make_shift_drag(rule), more_drag = make_shift_drag(more);
      const EngagementResult r_d0 = EngagementSimulator(rule, *rule_drag).simulate();
      const EngagementResult r_d1 = EngagementSimulator(more, *more_drag).simulate();
      ++counts[label(r_d0)];
      ++counts[label(r_d1)];
      for (const auto* r : {&r_p, &r_d0, &r_d1})
        if (const std::string why = check_result(c, *r); !why.empty()) local.push_back("point " + std::to_string(i) + ": " + why);
      const bool drag_pair = given(r_d0.sync_time_s) && given(r_d1.sync_time_s);
      if (drag_pair && r_d1.sync_time_s < r_d0.sync_time_s)
        local.push_back("point " + std::to_string(i) + ": 0.5 N m more opposing drag shortened synchronisation");
      std::lock_guard lock(mutex);
      engagements += kAlignmentsPerPoint + 3;
      pressure_pairs += pressure_pair;
      drag_pairs += drag_pair;
      for (const auto& [k, n] : counts) outcomes[k] += n;
      failures.insert(failures.end(), local.begin(), local.end());
    }
  };
  std::vector<std::thread> threads;
  for (unsigned t = 0; t < std::max(2u, std::thread::hardware_concurrency()); ++t) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  std::cout << "property run: " << engagements << " engagements over " << points << " random designs and operating points;";
  for (const auto& [k, n] : outcomes) std::cout << " " << k << " " << n;
  std::cout << "; monotone pairs checked: pressure " << pressure_pairs << ", drag " << drag_pairs << "\n";
  for (std::size_t i = 0; i < std::min<std::size_t>(failures.size(), 20); ++i) ADD_FAILURE() << failures[i];
  EXPECT_TRUE(failures.empty()) << failures.size() << " violations";
  EXPECT_GE(engagements, budget * 9 / 10);
  EXPECT_GT(outcomes["engaged"], engagements / 10) << "the draw must also cover designs that work";
  EXPECT_GT(pressure_pairs, points / 4);
  EXPECT_GT(drag_pairs, points / 4);
}

} // namespace
} // namespace syncopt::model
