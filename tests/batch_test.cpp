// Batches on a pool of threads (issue 10): the same bytes for any thread count, and the drag
// table shared only where the drag's inputs are the same.

#include <gtest/gtest.h>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/model/drag_torque.hpp"
#include "syncopt/tests/support/run_cli.hpp"

namespace syncopt::test {
namespace {

TEST(Batch, SweepIsByteIdenticalForAnyThreadCount) {
  const auto dir = scratch_dir("sweep_threads");
  for (const std::string& sweep : {std::string("--param cone.angle_deg --from 6 --to 10 --steps 9"),
                                   std::string("--param oil.temperature_c --values 40,0,-20,80")}) {
    const CliResult one = run_cli("sweep --json --threads 1 " + sweep, dir);
    const CliResult two = run_cli("sweep --json --threads 2 " + sweep, dir);
    const CliResult many = run_cli("sweep --json --threads 7 " + sweep, dir);
    ASSERT_EQ(one.exit_code, 0) << one.err;
    std::string hash_one, hash_many;
    EXPECT_EQ(without_provenance(one.out, &hash_one), without_provenance(two.out)) << sweep;
    EXPECT_EQ(without_provenance(one.out), without_provenance(many.out, &hash_many)) << sweep;
    EXPECT_EQ(hash_one, hash_many);
  }
  std::filesystem::remove_all(dir);
}

TEST(Batch, CheckDragmapAndWhatifAreByteIdenticalForAnyThreadCount) {
  const auto dir = scratch_dir("check_threads");
  const std::string dct6 = "--case '" + bundled_case("dct6.toml").string() + "' ";
  for (const std::string& command : {"check " + dct6 + "--oil-temp 40,-20 --json", "dragmap " + dct6 + "--oil-temp 40,-20 --speeds 5 --json",
                                     "whatif " + dct6 + "--gear 4 --oil-temp -20 --json"}) {
    const CliResult one = run_cli(command + " --threads 1", dir);
    const CliResult two = run_cli(command + " --threads 2", dir);
    const CliResult many = run_cli(command + " --threads 5", dir);
    ASSERT_FALSE(one.out.empty()) << one.err;
    EXPECT_EQ(without_provenance(one.out), without_provenance(two.out)) << command;
    EXPECT_EQ(without_provenance(one.out), without_provenance(many.out)) << command;
  }
  std::filesystem::remove_all(dir);
}

TEST(ShiftDrag, SameShiftDragSeesEveryDragInput) {
  const model::Case c = cases::load_case_file(bundled_case("paper_4th_gear.toml")).gears.front();
  model::Case geometry = c;
  geometry.cone.angle_rad += 0.01;
  geometry.chamfer.pitch_radius_m += 0.001;
  EXPECT_TRUE(model::same_shift_drag(c, geometry)) << "the synchroniser does not change the drag";
  for (auto change : std::vector<void (*)(model::Case&)>{
           [](model::Case& d) { d.oil.temperature_k += 1; },
           [](model::Case& d) { d.operating.engine_speed_rad_s += 1; },
           [](model::Case& d) { d.operating.previous_gear = 3; },
           [](model::Case& d) { d.transmission.clutch2.clearance_m *= 1.1; },
           [](model::Case& d) { d.drag.components.churning = false; },
           [](model::Case& d) { d.oil.kinematic_viscosity_40c_m2_s *= 1.01; }}) {
    model::Case d = c;
    change(d);
    EXPECT_FALSE(model::same_shift_drag(c, d));
  }
}

} // namespace
} // namespace syncopt::test
