#include "apps/synchroniser_problem.hpp"

#include <algorithm>
#include <cmath>

#include "model/oil.hpp"

namespace syncopt::apps {
namespace {

constexpr double kDeg = model::kPi / 180.0;
// x = (cone angle deg, cone diameter mm, chamfer angle deg, chamfer pitch diameter mm); the
// constraint modules' gradients are in (rad, m radius): d/dx_i = d/d(SI) * this.
constexpr double kToSi[4] = {kDeg, 0.5e-3, kDeg, 0.5e-3};

// Constraint order: the closed-form ones (analytic gradients), then thermal.
const std::vector<std::string> kNames = {"cone_lock",        "blocking",         "sync_capacity", "block_out", "indexing",
                                         "radius_ratio_min", "radius_ratio_max", "sleeve_travel", "thermal"};

} // namespace

SynchroniserProblem::SynchroniserProblem(const model::Case& base, int cone_count, int alignments)
    : base_(base), alignments_(alignments) {
  base_.cone.count = cone_count;
  map_ = model::drag_map(base_, base_.requirements.oil_temperatures_k, base_.requirements.map_speeds);
  // The drag of a shift does not depend on the synchroniser: build it once.
  design_drag_ = model::make_shift_drag(base_);
  if (model::given(base_.requirements.severe_engine_speed_rad_s)) {
    severe_drag_ = model::make_shift_drag(
        constraints::at_operating_point(base_, base_.requirements.severe_engine_speed_rad_s, base_.oil.temperature_k));
  }
}

std::vector<optim::Variable> SynchroniserProblem::variables() const {
  const model::DesignBounds& b = base_.bounds;
  const std::vector<double> s = start();
  return {{"cone_angle_deg", "deg", b.cone_angle_min_rad / kDeg, b.cone_angle_max_rad / kDeg, s[0]},
          {"mean_cone_diameter_mm", "mm", b.cone_radius_min_m * 2e3, b.cone_radius_max_m * 2e3, s[1]},
          {"chamfer_angle_deg", "deg", b.chamfer_angle_min_rad / kDeg, b.chamfer_angle_max_rad / kDeg, s[2]},
          {"chamfer_pitch_diameter_mm", "mm", b.chamfer_radius_min_m * 2e3, b.chamfer_radius_max_m * 2e3, s[3]}};
}

std::vector<double> SynchroniserProblem::start() const {
  const model::DesignBounds& b = base_.bounds;
  return {std::clamp(base_.cone.angle_rad, b.cone_angle_min_rad, b.cone_angle_max_rad) / kDeg,
          std::clamp(base_.cone.mean_radius_m, b.cone_radius_min_m, b.cone_radius_max_m) * 2e3,
          std::clamp(base_.chamfer.angle_rad, b.chamfer_angle_min_rad, b.chamfer_angle_max_rad) / kDeg,
          std::clamp(base_.chamfer.pitch_radius_m, b.chamfer_radius_min_m, b.chamfer_radius_max_m) * 2e3};
}

std::vector<std::string> SynchroniserProblem::constraint_names() const { return kNames; }

model::Case SynchroniserProblem::design(const std::vector<double>& x) const {
  model::Case d = base_;
  d.cone.angle_rad = x[0] * kDeg;
  d.cone.mean_radius_m = x[1] * 0.5e-3;
  d.chamfer.angle_rad = x[2] * kDeg;
  d.chamfer.pitch_radius_m = x[3] * 0.5e-3;
  return d;
}

std::vector<constraints::ConstraintResult> SynchroniserProblem::closed_form(const model::Case& d) const {
  const auto geometry = constraints::geometry_terms(d);
  // geometry_terms: [0] ratio min, [1] ratio max, ..., last: sleeve travel (constraints/geometry.cpp).
  return {constraints::cone_lock(d),        constraints::blocking(d),   constraints::sync_capacity(d, map_),
          constraints::block_out(d, map_),  constraints::indexing(d, map_), geometry[0],
          geometry[1],                      geometry.back()};
}

optim::PointValues SynchroniserProblem::evaluate(const std::vector<double>& x) {
  const model::Case d = design(x);
  optim::PointValues v;
  for (const auto& r : closed_form(d)) v.constraints.push_back(r.margin);
  // Objective: the design shift, phases 0-4 once, indexing for each alignment.
  model::EngagementSimulator sim(d, *design_drag_);
  const auto prefix = sim.run_to_indexing();
  const double pitch = 2.0 * model::kPi / d.chamfer.teeth;
  double total = 0;
  int failed = 0;
  std::vector<constraints::ShiftEvidence> shifts;
  const double rpm = 60.0 / (2.0 * model::kPi);
  for (int k = 0; k < alignments_; ++k) {
    const model::EngagementResult r = sim.finish(*prefix, (k + 0.5) * pitch / alignments_);
    const bool engaged = r.outcome == model::Outcome::Engaged;
    failed += engaged ? 0 : 1;
    total += engaged ? r.total_time_s : d.solver.max_time_s;
    if (k == 0)
      shifts.push_back({"design shift", d.operating.previous_gear, d.operating.engine_speed_rad_s * rpm,
                        d.oil.temperature_k - model::kCelsiusToKelvin, r});
  }
  v.objective = total / alignments_;
  failed_alignments_ = failed;
  if (severe_drag_) {
    const model::Case severe = constraints::at_operating_point(d, d.requirements.severe_engine_speed_rad_s, d.oil.temperature_k);
    shifts.push_back({"severe shift", d.operating.previous_gear, severe.operating.engine_speed_rad_s * rpm,
                      d.oil.temperature_k - model::kCelsiusToKelvin, model::EngagementSimulator(severe, *severe_drag_).simulate()});
  }
  v.constraints.push_back(constraints::thermal(d, shifts).margin);
  return v;
}

bool SynchroniserProblem::constraint_gradient(int i, const std::vector<double>& x, std::vector<double>& grad) {
  if (i >= static_cast<int>(kNames.size()) - 1) return false; // thermal needs simulations
  const auto results = closed_form(design(x));
  const auto& g = results.at(i).gradient;
  if (!g) return false;
  grad.resize(4);
  for (int k = 0; k < 4; ++k) grad[k] = (*g)[k] * kToSi[k];
  return true;
}

} // namespace syncopt::apps
