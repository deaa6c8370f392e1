// Issue 22, item 2: the price of each limit. Ipopt's multiplier of an active condition against
// re-solving with its required margin raised and lowered (within 2 %), the signs of the bound
// and parameter prices, and the least violation where nothing in the bounds is feasible.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/design/prices.hpp"
#include "syncopt/design/synchroniser_problem.hpp"
#include "syncopt/tests/support/run_cli.hpp"

namespace syncopt {
namespace {

const cases::CaseSet& dct6() {
  static const cases::CaseSet set = cases::load_case_file(test::bundled_case("dct6.toml"));
  return set;
}

const design::Price* find(const design::GearPrices& g, const std::string& what) {
  for (const auto& p : g.prices)
    if (p.what == what) return &p;
  return nullptr;
}

// dct6 gear 4, design objective: the optimum sits on cone lock, the cone diameter's upper bound
// and the package's room to the input shaft (109.61 ms). Each active condition's multiplier says
// what re-solving with 1 % more required margin costs; more room at the bound and more supply
// pressure make it faster, one more cone too.
TEST(Prices, TheMultiplierOfAnActiveConditionAgreesWithReSolving) {
  design::PriceOptions o;
  o.threads = 2;
  const design::GearPrices g = design::gear_prices(dct6().gear(4), design::Objective::Design, o);
  ASSERT_TRUE(g.feasible);
  EXPECT_NEAR(g.optimum_s, 0.10961, 2e-5);
  EXPECT_LT(g.optimum_s, g.case_s);
  const design::Price* lock = find(g, "cone_lock");
  ASSERT_NE(lock, nullptr);
  ASSERT_TRUE(lock->change_s && lock->multiplier_change_s);
  EXPECT_FALSE(lock->one_sided);
  EXPECT_GT(*lock->change_s, 0) << "a larger required margin costs time";
  EXPECT_NEAR(*lock->multiplier_change_s, *lock->change_s, 0.02 * std::abs(*lock->change_s));
  const design::Price* package = find(g, "package_outer_radius");
  ASSERT_NE(package, nullptr);
  ASSERT_TRUE(package->change_s && package->multiplier_change_s);
  EXPECT_GT(*package->change_s, 0) << "less room for the sleeve costs time";
  EXPECT_NEAR(*package->multiplier_change_s, *package->change_s, 0.02 * std::abs(*package->change_s));
  EXPECT_EQ(find(g, "bounds.chamfer_pitch_diameter_max_mm"), nullptr) << "the package, not the bound, holds the pitch diameter";
  for (const std::string bound : {"bounds.cone_diameter_max_mm"}) {
    const design::Price* p = find(g, bound);
    ASSERT_NE(p, nullptr) << bound;
    ASSERT_TRUE(p->change_s) << bound;
    EXPECT_LT(*p->change_s, 0) << bound << ": more room is faster";
    EXPECT_DOUBLE_EQ(p->step, 1.0);
  }
  const design::Price* pressure = find(g, "actuator.supply_pressure_bar");
  ASSERT_TRUE(pressure && pressure->change_s);
  EXPECT_LT(*pressure->change_s, 0);
  const design::Price* cones = find(g, "cone.count");
  ASSERT_TRUE(cones && cones->change_s);
  EXPECT_LT(*cones->change_s, 0);
  // Only active conditions are priced: blocking (40 % margin) is not.
  EXPECT_EQ(find(g, "blocking"), nullptr);
}

// Cold oil in gear 4's map: no design in the bounds holds block-out. The least violation is at
// least as small as the case design's, and block-out stays violated there.
TEST(Prices, WhereNothingIsFeasibleTheLeastViolationSaysWhatStaysViolated) {
  model::Case c = dct6().gear(4);
  c.requirements.oil_temperatures_k = {313.15, 253.15};
  design::PriceOptions o;
  o.threads = 2;
  const design::GearPrices g = design::gear_prices(c, design::Objective::Design, o);
  ASSERT_FALSE(g.feasible);
  ASSERT_TRUE(g.least);
  const auto& v = g.least->violated;
  EXPECT_TRUE(std::any_of(v.begin(), v.end(), [](const auto& p) { return p.first == "block_out" && p.second < -1.0; }));
  design::SynchroniserProblem problem(c, c.cone.count, design::Objective::Design, 8);
  double at_case = 0;
  for (double m : problem.evaluate(problem.start()).constraints)
    if (m < 0) at_case += m * m;
  EXPECT_LE(g.least->total, at_case);
  EXPECT_TRUE(g.prices.empty());
  // One more cone raises the synchronising capacity: sync_capacity's margin there rises; a
  // higher supply pressure raises the chamfers' block-out capacity less than the cone's torque.
  const auto cones = std::find_if(g.least->reliefs.begin(), g.least->reliefs.end(), [](const auto& r) { return r.what == "cone.count"; });
  ASSERT_NE(cones, g.least->reliefs.end());
  const auto sync = std::find_if(cones->changes.begin(), cones->changes.end(), [](const auto& p) { return p.first == "sync_capacity"; });
  ASSERT_NE(sync, cones->changes.end());
  EXPECT_GT(sync->second, 0);
}

TEST(Prices, TheCommandRefusesTheWorstObjectiveAndPrintsPrices) {
  const auto dir = test::scratch_dir("prices_cli");
  const std::string c = "--case '" + test::bundled_case("dct6.toml").string() + "' ";
  const test::CliResult worst = test::run_cli(c + "prices --objective worst", dir);
  EXPECT_EQ(worst.exit_code, 2) << worst.err;
  const test::CliResult r = test::run_cli(c + "--json prices --gear 6 --max-evaluations 150", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const auto& g = j.at("gears").at(0);
  EXPECT_EQ(g.at("gear"), 6);
  ASSERT_TRUE(g.at("feasible").get<bool>());
  EXPECT_FALSE(g.at("prices").empty());
}

} // namespace
} // namespace syncopt
