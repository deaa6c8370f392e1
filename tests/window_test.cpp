// Issue 22, item 4: the design window. Its lines against the constraint modules evaluated on
// them and against a boundary solved by hand (cone lock), its markers against `check`, and the
// command's refusals and files.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/design/window.hpp"
#include "syncopt/tests/support/run_cli.hpp"

namespace syncopt {
namespace {

const model::Case& gear4() {
  static const cases::CaseSet set = cases::load_case_file(test::bundled_case("dct6.toml"));
  return set.gear(4);
}

const std::size_t kConeAngle = design::design_variable_index("cone.angle_deg");
const std::size_t kChamferAngle = design::design_variable_index("chamfer_angle_deg");

// dct6 gear 4 in the default plane, grids smaller than the command's (about 1 s).
const design::DesignWindow& window() {
  static const design::DesignWindow w = [] {
    design::WindowOptions o;
    o.fine = 41;
    o.coarse = 7;
    o.threads = 2;
    o.solver.max_evaluations = 120;
    return design::design_window(gear4(), kConeAngle, kChamferAngle, o);
  }();
  return w;
}

const design::WindowBoundary* boundary(const std::string& condition) {
  for (const auto& b : window().boundaries)
    if (b.condition == condition) return &b;
  return nullptr;
}

double margin_at(const std::string& condition, design::PlanePoint p) {
  for (const auto& [name, m] : design::window_margins(gear4(), kConeAngle, kChamferAngle, p, 8))
    if (name == condition) return m;
  throw std::runtime_error("no condition " + condition);
}

// Cone lock holds where sin(alpha) > mu_C,S / (1 - lock margin): a vertical line at
// asin(0.11 / 0.95) = 6.6492 deg, whatever the chamfer angle.
TEST(DesignWindow, TheConeLockLineIsWhereTheHandFormulaPutsIt) {
  const design::WindowBoundary* lock = boundary("cone_lock");
  ASSERT_NE(lock, nullptr);
  ASSERT_EQ(lock->lines.size(), 1u);
  EXPECT_FALSE(lock->simulated);
  const double alpha_deg = std::asin(gear4().cone.friction_static / (1 - gear4().requirements.lock_margin)) * 180 / model::kPi;
  EXPECT_NEAR(alpha_deg, 6.6492, 1e-4);
  for (const auto& p : lock->lines[0]) EXPECT_NEAR(p[0], alpha_deg, 1e-6) << "at chamfer " << p[1];
  EXPECT_NEAR(lock->lines[0].front()[1], 55.0, 1e-9); // crosses the plane from bound to bound
  EXPECT_NEAR(lock->lines[0].back()[1], 75.0, 1e-9);
}

// Every closed-form line's points have zero margin by the module itself (bisected to 2^-24 of a
// grid cell); a simulated line's (thermal, smooth) to a fraction of a per cent (2^-6 of a coarse cell).
TEST(DesignWindow, EveryLinePointHasZeroMarginByTheConstraintModule) {
  int checked = 0;
  for (const auto& b : window().boundaries) {
    if (b.condition == "engagement") continue; // a step in the alignments: its sign changes, the value jumps
    for (const auto& line : b.lines)
      for (std::size_t i = 0; i < line.size(); i += b.simulated ? 1 : 5) {
        EXPECT_NEAR(margin_at(b.condition, line[i]), 0.0, b.simulated ? 5e-3 : 1e-6) << b.condition << " at (" << line[i][0] << ", " << line[i][1] << ")";
        ++checked;
      }
  }
  EXPECT_GT(checked, 20);
  ASSERT_NE(boundary("blocking"), nullptr);
  ASSERT_NE(boundary("thermal"), nullptr);
  EXPECT_TRUE(boundary("thermal")->simulated);
}

// The markers as `check` sees them: the case's design feasible at 118.85 ms, the plane's fastest
// feasible and not slower; the shaded share between the region right of cone lock and above
// blocking (about two thirds) and the whole.
TEST(DesignWindow, TheMarkersAreCheckedAndTheFastestIsNotSlower) {
  const design::DesignWindow& w = window();
  EXPECT_TRUE(w.design.feasible);
  EXPECT_NEAR(w.design.at[0], 7.0, 1e-12);
  EXPECT_NEAR(w.design.at[1], 60.0, 1e-12);
  ASSERT_TRUE(w.design.time_s);
  EXPECT_NEAR(*w.design.time_s, 0.11885, 5e-5);
  ASSERT_TRUE(w.optimum);
  EXPECT_TRUE(w.optimum->feasible);
  EXPECT_LE(*w.optimum->time_s, *w.design.time_s);
  EXPECT_FALSE(w.fix) << "a feasible design needs no fix";
  EXPECT_GT(w.feasible_fraction, 0.5);
  EXPECT_LT(w.feasible_fraction, 0.8);
  // The shading agrees with the modules at a point clearly inside and one clearly outside.
  auto shaded = [&](double x, double y) {
    const int i = static_cast<int>(std::lround((x - w.x.lower) / (w.x.upper - w.x.lower) * (w.fine - 1)));
    const int j = static_cast<int>(std::lround((y - w.y.lower) / (w.y.upper - w.y.lower) * (w.fine - 1)));
    return w.feasible[static_cast<std::size_t>(j * w.fine + i)] != 0;
  };
  EXPECT_TRUE(shaded(8.0, 70.0));
  EXPECT_FALSE(shaded(6.2, 70.0)) << "cone lock";
  EXPECT_FALSE(shaded(9.5, 56.0)) << "blocking";
}

TEST(WindowCli, TheCommandRefusesBadPlanesAndWritesItsFiles) {
  const auto dir = test::scratch_dir("window_cli");
  const std::string c = "--case '" + test::bundled_case("dct6.toml").string() + "' ";
  for (const std::string bad : {"window --vars cone.angle_deg", "window --vars cone.angle_deg,cone_angle_deg", "window --vars cone.angle_deg,oil.temperature_c",
                                "window --fine nan", "window --coarse 2", "window --gear 9"}) {
    const test::CliResult r = test::run_cli(c + bad, dir);
    EXPECT_EQ(r.exit_code, 2) << bad << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << bad;
  }
  const test::CliResult named = test::run_cli(c + "window --vars cone.angle_deg,foo", dir);
  EXPECT_NE(named.err.find("'foo' is not a design variable; accepted: cone.angle_deg, cone.mean_diameter_mm, chamfer.angle_deg, chamfer.pitch_diameter_mm"),
            std::string::npos) << named.err;
  const auto out = dir / "result";
  const test::CliResult r = test::run_cli(c + "--json window --gear 6 --fine 21 --coarse 5 --no-search --out '" + out.string() + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const auto& w = j.at("windows").at(0);
  EXPECT_EQ(w.at("gear"), 6);
  EXPECT_EQ(w.at("x").at("key"), "cone.angle_deg");
  EXPECT_TRUE(w.at("optimum").is_null()) << "--no-search";
  bool lock = false;
  for (const auto& b : w.at("boundaries"))
    if (b.at("condition") == "cone_lock") lock = !b.at("polylines").at(0).empty();
  EXPECT_TRUE(lock);
  EXPECT_TRUE(std::filesystem::exists(out / "window.json"));
  EXPECT_TRUE(std::filesystem::exists(out / "window_gear6.svg") || !std::filesystem::exists("/usr/bin/gnuplot"));
}

} // namespace
} // namespace syncopt
