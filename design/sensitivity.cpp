#include "syncopt/design/sensitivity.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "syncopt/cases/case_schema.hpp"
#include "syncopt/design/variables.hpp"
#include "syncopt/model/design_variables.hpp"
#include "syncopt/model/dct_drag.hpp"

namespace syncopt::design {
namespace {

struct Values {
  double objective_s = 0;
  std::vector<double> margins;
};

// The objective and every margin of `c`, with the base's evaluator where the drag is the same.
Values values_at(const model::Case& c, const DesignEvaluator& shared, Objective objective,
                 int alignments) {
  std::unique_ptr<DesignEvaluator> own;
  const DesignEvaluator* evaluator = &shared;
  if (!shared.serves(c)) { // the oil's temperature included
    own = std::make_unique<DesignEvaluator>(c, objective, alignments);
    evaluator = own.get();
  }
  const DesignEvaluation e = evaluator->evaluate(c);
  Values v;
  v.objective_s = e.objective_s;
  for (const auto& r : evaluator->recheck(e).constraints) v.margins.push_back(r.margin);
  return v;
}

// `c` with the key at `file_value` (in the key's unit).
model::Case with_value(model::Case c, const cases::KeySpec& spec, double file_value) {
  spec.set_si(c, file_value * spec.scale + spec.offset);
  return c;
}

} // namespace

const MarginDerivative* most_affected(const ParameterSensitivity& p) {
  const MarginDerivative* most = nullptr;
  for (const MarginDerivative& m : p.d_margins)
    if (m.derivative != 0 && (!most || std::abs(m.derivative) > std::abs(most->derivative))) most = &m;
  return most;
}

const std::vector<std::string>& sensitivity_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> out;
    for (const model::DesignVariableInfo& v : model::design_variables()) out.emplace_back(v.case_key);
    // What the engineer does not choose but must know the answer's dependence on.
    for (const char* k : {"cone.friction_dynamic", "chamfer.friction", "actuator.supply_pressure_bar", "oil.temperature_c",
                          "gear.reflected_inertia_kgm2", "operating.engine_speed_rpm"})
      out.emplace_back(k);
    return out;
  }();
  return keys;
}

GearSensitivity sensitivity(const model::Case& original, Objective objective, int alignments, double relative_step) {
  model::Case c = original;
  // A derived inertia is made explicit, so that it can be varied like a given one.
  if (!c.gear.reflected_inertia_kgm2) c.gear.reflected_inertia_kgm2 = model::reflected_inertia_kgm2(c);
  const DesignEvaluator evaluator(c, objective, alignments);
  const DesignEvaluation at_design = evaluator.evaluate(c);
  GearSensitivity out;
  out.gear = c.gear.number;
  out.objective = objective;
  out.objective_s = at_design.objective_s;
  out.constraints = evaluator.recheck(at_design).constraints;
    for (const std::string& key : sensitivity_keys()) {
    const cases::KeySpec* spec = cases::find_key(key);
    if (!spec || !spec->si(c)) throw std::logic_error("sensitivity key " + key + " is not a number the design states");
    ParameterSensitivity p;
    p.key = key;
    p.unit = std::string(spec->unit);
    const double si = *spec->si(c);
    p.value = (si - spec->offset) / spec->scale;
    p.step = relative_step * (p.value != 0 ? std::abs(p.value) : spec->max - spec->min);
    const double h = p.step;
    auto inside = [&](double v) { return (spec->min_open ? v > spec->min : v >= spec->min) && (spec->max_open ? v < spec->max : v <= spec->max); };
    auto at = [&](double v) { return values_at(with_value(c, *spec, v), evaluator, objective, alignments); };
    std::vector<double> d1, d2; // per quantity: objective, then the margins
    auto differences = [](const Values& plus, const Values& minus, double width) {
      std::vector<double> d = {(plus.objective_s - minus.objective_s) / width};
      for (std::size_t i = 0; i < plus.margins.size(); ++i) d.push_back((plus.margins[i] - minus.margins[i]) / width);
      return d;
    };
    if (inside(p.value - 2 * h) && inside(p.value + 2 * h)) {
      d1 = differences(at(p.value + h), at(p.value - h), 2 * h);
      d2 = differences(at(p.value + 2 * h), at(p.value - 2 * h), 4 * h);
    } else { // one-sided, towards the inside of the range
      p.one_sided = true;
      const double s = inside(p.value + 2 * h) ? 1.0 : -1.0;
      Values here{at_design.objective_s, {}};
      for (const auto& r : out.constraints) here.margins.push_back(r.margin);
      d1 = differences(at(p.value + s * h), here, s * h);
      d2 = differences(at(p.value + 2 * s * h), here, 2 * s * h);
    }
    p.d_objective = d1[0];
    // Central differences: error ~ (D(h) - D(2h)) / 3 (Richardson); one-sided: D(h) - D(2h).
    p.error = std::abs(d1[0] - d2[0]) / (p.one_sided ? 1.0 : 3.0);
    // A key with an offset (a temperature in degC) is relative to its SI zero (kelvin).
    const double from_zero = spec->offset != 0 ? si / spec->scale : p.value;
    p.elasticity = p.d_objective * from_zero / out.objective_s;
    const auto& table = model::design_variables();
    const auto variable = std::find_if(table.begin(), table.end(), [&](const model::DesignVariableInfo& v) { return v.case_key == key; });
    for (std::size_t i = 0; i < out.constraints.size(); ++i) {
      MarginDerivative m;
      m.constraint = out.constraints[i].name;
      m.derivative = d1[i + 1];
      const auto& g = out.constraints[i].gradient;
      if (variable != table.end() && g) {
        m.derivative = (*g)[variable->id] * variable->si_per_unit;
        m.analytic = true;
      }
      p.d_margins.push_back(m);
    }
    out.parameters.push_back(std::move(p));
  }
  std::stable_sort(out.parameters.begin(), out.parameters.end(), [](const ParameterSensitivity& a, const ParameterSensitivity& b) {
    return std::abs(a.elasticity) > std::abs(b.elasticity);
  });
  return out;
}

} // namespace syncopt::design
