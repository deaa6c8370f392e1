#include "syncopt/design/drag_knobs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "syncopt/cases/case_schema.hpp"
#include "syncopt/constraints/registry.hpp"
#include "syncopt/model/oil.hpp"

namespace syncopt::design {
namespace {

// One knob's step: its keys, each times `factor` (decisions "Constraints" on the steps).
struct KnobStep {
  std::string what;
  std::vector<std::string> keys;
  double factor;
};

// The steps an engineer would try first at a cold start, each within what the hardware allows:
// the open pack's cooling flow halved (a cold-start flow strategy), its clearance 50 % wider (a
// pack redesign), the oil one ISO VG grade thinner (VG 32 to VG 22 is 0.69; both reference
// viscosities, the cold point too where the case gives one), the windage shrouded to half,
// low-friction bearings (half the Palmgren factor).
std::vector<KnobStep> knob_steps() {
  return {{"half the cooling flow to the open pack K1", {"clutch1.open_flow_l_min"}, 0.5},
          {"half the cooling flow to the open pack K2", {"clutch2.open_flow_l_min"}, 0.5},
          {"pack K1's clearance 50 % wider", {"clutch1.clearance_mm"}, 1.5},
          {"pack K2's clearance 50 % wider", {"clutch2.clearance_mm"}, 1.5},
          {"an oil one ISO VG grade thinner (x0.69)", {"oil.viscosity_40c_mm2_s", "oil.viscosity_100c_mm2_s", "oil.viscosity_cold_mm2_s"}, 22.0 / 32.0},
          {"windage shrouded to half", {"windage.multiplier"}, 0.5},
          {"low-friction ball supports (half f0)", {"bearings.support_f0"}, 0.5},
          {"low-friction needle bearings (half f0)", {"bearings.needle_f0"}, 0.5}};
}

double file_value(const cases::KeySpec& k, double si) { return (si - k.offset) / k.scale; }

// A step's value as a drawing or a data sheet gives it: 4 significant digits (0.3 mm, not
// 0.30000000000000004; 24.06 mm^2/s).
double four_digits(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", v);
  return std::strtod(text, nullptr);
}

// The drag map's points at the failing point (its shift, engine speed and oil temperature).
std::vector<model::DragMapPoint> at_point(const std::vector<model::DragMapPoint>& map, const constraints::WorstPoint& w) {
  std::vector<model::DragMapPoint> out;
  for (const model::DragMapPoint& p : map)
    if (p.previous_gear == w.previous_gear && p.upshift == w.upshift && p.engine_rad_s * model::kRpmPerRadS == w.engine_speed_rpm &&
        p.oil_temperature_k - model::kCelsiusToKelvin == w.oil_temp_c)
      out.push_back(p);
  if (out.empty()) throw std::logic_error("the failing point is not a point of the drag map"); // the map's speeds do not depend on the knobs
  return out;
}

// The named constraint's value over `map` (the registry's one evaluation).
double value_of(const std::string& name, const model::Case& c, const std::vector<model::DragMapPoint>& map) {
  const std::vector<constraints::ShiftEvidence> no_shifts;
  for (const constraints::ConstraintSpec* s : constraints::constraints_for(c))
    if (s->name == name) return s->evaluate({c, map, no_shifts}).value;
  throw std::logic_error("no constraint " + name);
}

} // namespace

model::Case with_knob(model::Case c, const KnobChange& change) {
  const cases::KeySpec* k = cases::find_key(change.key);
  if (!k || k->kind != cases::ValueKind::Number) throw std::invalid_argument("no knob " + change.key);
  k->set_si(c, change.to * k->scale + k->offset);
  return c;
}

KnobTable drag_knob_table(const model::Case& c, const constraints::GearAssessment& a) {
  KnobTable out;
  const std::vector<DragRelief> relief = drag_relief(a);
  if (relief.empty() || c.drag.model != model::DragModel::Full) return out;
  out.at = *std::max_element(relief.begin(), relief.end(), [](const DragRelief& x, const DragRelief& y) { return x.reduction_nm() < y.reduction_nm(); });
  const std::vector<double>& temps = c.requirements.oil_temperatures_k;
  auto row = [&](std::string what, std::vector<KnobChange> changes) {
    KnobEffect e;
    e.what = std::move(what);
    e.changes = std::move(changes);
    model::Case changed = c;
    for (const KnobChange& k : e.changes) changed = with_knob(std::move(changed), k);
    const std::vector<model::DragMapPoint> map = model::drag_map(changed, temps, changed.requirements.map_speeds);
    e.drag_before_nm = out.at.drag_nm;
    e.drag_after_nm = value_of(out.at.constraint, changed, at_point(map, out.at.at));
    // The full assessment only where the drag map's conditions pass: a violated one is the verdict.
    bool map_passes = true;
    const std::vector<constraints::ShiftEvidence> no_shifts;
    for (const constraints::ConstraintSpec* s : constraints::constraints_for(changed))
      if (s->needs == constraints::Needs::DragMap && !s->evaluate({changed, map, no_shifts}).satisfied()) {
        map_passes = false;
        e.still_failing.emplace_back(s->name);
      }
    if (map_passes) {
      const constraints::GearAssessment with = constraints::assess_design(changed, map, changed.oil.temperature_k);
      e.passes = with.feasible;
      e.still_failing = failing_checks(with);
    }
    out.rows.push_back(std::move(e));
  };
  std::vector<KnobChange> all;
  for (const KnobStep& step : knob_steps()) {
    std::vector<KnobChange> changes;
    for (const std::string& key : step.keys) {
      const cases::KeySpec* k = cases::find_key(key);
      model::Case probe = c;
      const std::optional<double> si = k ? k->si(probe) : std::nullopt;
      if (!si) continue; // an optional key the case does not give (the oil's cold point)
      const double from = file_value(*k, *si);
      changes.push_back({key, std::string(k->unit), from, four_digits(from * step.factor)});
    }
    if (changes.empty() || std::all_of(changes.begin(), changes.end(), [](const KnobChange& k) { return k.from == 0; })) continue; // nothing to move
    all.insert(all.end(), changes.begin(), changes.end());
    row(step.what, std::move(changes));
  }
  if (out.rows.size() > 1) row("every knob above together", all);
  return out;
}

} // namespace syncopt::design
