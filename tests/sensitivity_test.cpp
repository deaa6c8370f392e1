// Sensitivities (design/sensitivity.hpp): the central differences agree with differences at a
// second step size, the analytic margin derivatives with differences of the margins, the
// elasticities with their definition, and the CLI names each parameter by its case key.

#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/cases/case_schema.hpp"
#include "syncopt/constraints/registry.hpp"
#include "syncopt/design/sensitivity.hpp"
#include "syncopt/tests/support/run_cli.hpp"

namespace syncopt::design {
namespace {

model::Case gear4() { return cases::load_case_file(test::bundled_case("dct6.toml")).gear(4); }

const GearSensitivity& at_1e3() {
  static const GearSensitivity s = sensitivity(gear4(), Objective::Design, 4, 1e-3);
  return s;
}

TEST(Sensitivity, AgreesWithASecondStepSize) {
  const GearSensitivity coarse = sensitivity(gear4(), Objective::Design, 4, 4e-3);
  ASSERT_EQ(coarse.parameters.size(), sensitivity_keys().size());
  for (const ParameterSensitivity& fine : at_1e3().parameters) {
    const auto it = std::find_if(coarse.parameters.begin(), coarse.parameters.end(),
                                 [&](const ParameterSensitivity& p) { return p.key == fine.key; });
    ASSERT_NE(it, coarse.parameters.end()) << fine.key;
    // Central differences: the truncation error grows with h^2 (16x from 1e-3 to 4e-3), so
    // the two agree within a few of the stated errors and within 2 % of the derivative.
    const double tolerance = std::max(10 * (fine.error + it->error), 0.02 * std::abs(fine.d_objective));
    EXPECT_NEAR(fine.d_objective, it->d_objective, tolerance) << fine.key;
    EXPECT_GT(std::abs(fine.d_objective), 3 * fine.error) << fine.key << ": a derivative lost in its error";
  }
}

TEST(Sensitivity, ElasticityIsTheRelativeDerivative) {
  const GearSensitivity& s = at_1e3();
  for (const ParameterSensitivity& p : s.parameters) {
    const double from_zero = p.key == "oil.temperature_c" ? p.value + 273.15 : p.value;
    EXPECT_NEAR(p.elasticity, p.d_objective * from_zero / s.objective_s, 1e-12) << p.key;
  }
  for (std::size_t i = 1; i < s.parameters.size(); ++i)
    EXPECT_GE(std::abs(s.parameters[i - 1].elasticity), std::abs(s.parameters[i].elasticity));
  // Physics: a longer synchronisation with a steeper cone, a shorter one with a larger cone,
  // more friction or more pressure, a longer one with more inertia (model.md eq 23).
  auto elasticity = [&](const std::string& key) {
    for (const ParameterSensitivity& p : s.parameters)
      if (p.key == key) return p.elasticity;
    return std::nan("");
  };
  EXPECT_GT(elasticity("cone.angle_deg"), 0);
  EXPECT_LT(elasticity("cone.mean_diameter_mm"), 0);
  EXPECT_LT(elasticity("cone.friction_dynamic"), 0);
  EXPECT_LT(elasticity("actuator.supply_pressure_bar"), 0);
  EXPECT_GT(elasticity("gear.reflected_inertia_kgm2"), 0);
}

TEST(Sensitivity, AnalyticMarginDerivativesMatchDifferences) {
  const model::Case c = gear4();
  int analytic = 0;
  for (const ParameterSensitivity& p : at_1e3().parameters) {
    const cases::KeySpec* spec = cases::find_key(p.key);
    ASSERT_NE(spec, nullptr);
    for (const MarginDerivative& m : p.d_margins) {
      if (!m.analytic) continue;
      ++analytic;
      auto margin_at = [&](double file_value) {
        model::Case d = c;
        spec->set_si(d, file_value * spec->scale + spec->offset);
        for (const auto& spec_c : constraints::registry())
          if (spec_c.name == m.constraint && !spec_c.simulated()) {
            const std::vector<model::DragMapPoint> map =
                model::drag_map(d, d.requirements.oil_temperatures_k, d.requirements.map_speeds);
            const std::vector<constraints::ShiftEvidence> none;
            return spec_c.evaluate({d, map, none}).margin;
          }
        return std::nan("");
      };
      const double h = 1e-4 * p.value;
      const double fd = (margin_at(p.value + h) - margin_at(p.value - h)) / (2 * h);
      EXPECT_NEAR(m.derivative, fd, 1e-5 + 1e-4 * std::abs(fd)) << p.key << " " << m.constraint;
    }
  }
  EXPECT_GE(analytic, 4 * 5); // every closed-form constraint against every design variable
}

TEST(SensitivityCli, JsonNamesCaseKeysAndEveryMargin) {
  const auto dir = test::scratch_dir("sensitivity");
  const test::CliResult r = test::run_cli("sensitivity --case '" + test::bundled_case("dct6.toml").string() + "' --gear 4 --json", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const auto& g = j["gears"][0];
  EXPECT_EQ(g["gear"], 4);
  EXPECT_EQ(g["objective"], "design");
  ASSERT_EQ(g["parameters"].size(), sensitivity_keys().size());
  for (const auto& p : g["parameters"]) {
    EXPECT_NE(cases::find_key(p["key"].get<std::string>()), nullptr) << p["key"];
    for (const char* key : {"value", "d_objective", "elasticity", "d_objective_error", "step", "d_margins"})
      EXPECT_TRUE(p.contains(key)) << key;
    std::vector<std::string> names;
    for (const auto& [name, value] : p["d_margins"].items()) names.push_back(name);
    std::vector<std::string> registry;
    const model::Case dct6_4 = cases::load_case_file(test::bundled_case("dct6.toml")).gear(4);
    for (const auto* s : constraints::constraints_for(dct6_4)) registry.emplace_back(s->name);
    std::sort(registry.begin(), registry.end());
    EXPECT_EQ(names, registry); // nlohmann's object keeps its keys sorted
  }
  for (const char* bad : {"--step 0", "--step nan", "--step 0.5", "--objective fastest"}) {
    const test::CliResult b = test::run_cli("sensitivity --gear 4 " + std::string(bad), dir);
    EXPECT_EQ(b.exit_code, 2) << bad << "\n" << b.err;
  }
}

} // namespace
} // namespace syncopt::design
