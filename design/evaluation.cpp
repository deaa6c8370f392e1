#include "syncopt/design/evaluation.hpp"
#include "syncopt/common/input_error.hpp"

#include <algorithm>
#include <map>
#include <tuple>
#include <stdexcept>

#include "syncopt/constraints/assessment.hpp"
#include "syncopt/constraints/registry.hpp"
#include "syncopt/model/drag_map.hpp"
#include "syncopt/model/oil.hpp"

namespace syncopt::design {
namespace {

using constraints::evidence_of;
using constraints::shift_name;

} // namespace

double PointResult::margin() const {
  // Half a step and half the shortfall: a slope for gradient solvers, and a violation COBYLA
  // does not settle for (the shortfall alone, often a few per cent, let it stop infeasible).
  if (early_failure_depth) return -0.5 * (1 + *early_failure_depth);
  if (failing_fraction > allowed_failing_fraction) return -(failing_fraction - allowed_failing_fraction) / (1 - allowed_failing_fraction);
  if (engaged_alignments + bridged_alignments == 0) return -1; // no time to weigh
  return (point.time_limit_s - slowest_s) / point.time_limit_s;
}

std::vector<constraints::ShiftEvidence> DesignEvaluation::all_shifts() const {
  std::vector<constraints::ShiftEvidence> out = shifts;
  if (envelope)
    for (const PointResult& p : points) out.push_back(p.evidence);
  return out;
}

const PointResult& DesignEvaluation::worst() const {
  return *std::max_element(points.begin(), points.end(), [](const PointResult& a, const PointResult& b) { return a.time_s < b.time_s; });
}

DesignEvaluator::DesignEvaluator(const model::Case& base, Objective objective, int design_alignments)
    : base_(base), objective_(objective) {
  design_drag_ = model::make_shift_drag(base_);
  if (base_.requirements.severe_engine_speed_rad_s)
    severe_drag_ = model::make_shift_drag(
        constraints::at_operating_point(base_, *base_.requirements.severe_engine_speed_rad_s, base_.oil.temperature_k));
  std::vector<double> temperatures = base_.requirements.oil_temperatures_k;
  if (objective_ == Objective::Design) {
    EnvelopePoint p;
    p.gear = base_.gear.number;
    p.previous_gear = base_.operating.previous_gear;
    p.upshift = p.previous_gear < base_.gear.number;
    p.engine_speed_rad_s = base_.operating.engine_speed_rad_s;
    p.oil_temperature_k = base_.oil.temperature_k;
    p.weight = 1;
    p.time_limit_s = base_.solver.max_time_s;
    points_ = {p};
    alignments_ = {design_alignments};
    point_drag_ = {design_drag_.get()};
  } else {
    if (base_.drag.model == model::DragModel::Constant)
      throw common::InputError("objective",
                               "needs drag.model = \"full\": a constant drag has no speed, temperature or shift direction for the operating "
                               "envelope to vary",
                               std::string(name_of(objective_)));
    points_ = envelope_points(base_);
    if (points_.empty())
      throw common::InputError("", "gear " + std::to_string(base_.gear.number) + " has no operating envelope: objective " +
                                  name_of(objective_) + " needs the case's [envelope] (envelope.engine_speeds_rpm, envelope.oil_temps_c)");
    // Points that differ only in their friction corner share a drag table: keyed by what the
    // shift is (shift_at), so the set-up is linear in the points.
    std::map<std::tuple<int, double, double>, const model::ShiftDrag*> by_shift;
    for (const EnvelopePoint& p : points_) {
      alignments_.push_back(base_.envelope.alignments);
      const auto key = std::tuple{p.previous_gear, p.engine_speed_rad_s, p.oil_temperature_k};
      auto found = by_shift.find(key);
      if (found == by_shift.end()) {
        drags_.push_back(model::make_shift_drag(shift_at(base_, p)));
        found = by_shift.emplace(key, drags_.back().get()).first;
      }
      point_drag_.push_back(found->second);
      if (!p.cold && std::find(temperatures.begin(), temperatures.end(), p.oil_temperature_k) == temperatures.end())
        temperatures.push_back(p.oil_temperature_k);
    }
  }
  // The map-based constraints hold at the envelope's temperatures too, but for its cold points:
  // those are held to their own acceptance, a simulated engagement within the cold time limit.
  map_ = model::drag_map(base_, temperatures, base_.requirements.map_speeds);
}

DesignEvaluator::~DesignEvaluator() = default;

bool DesignEvaluator::serves(const model::Case& c) const {
  return model::same_shift_drag(c, base_) && c.operating == base_.operating && c.requirements == base_.requirements &&
         c.envelope == base_.envelope && c.solver == base_.solver;
}

PointResult DesignEvaluator::run_point(const model::Case& design, std::size_t i) const {
  const model::Case c = case_at(design, points_[i]);
  model::EngagementSimulator sim(c, *point_drag_[i]);
  const auto prefix = sim.run_to_indexing();
  const int n = alignments_[i];
  PointResult r;
  r.point = points_[i];
  r.outcome = model::Outcome::Engaged;
  double engaged_sum = 0, failed_sum = 0;
  // Each alignment stands for its share of the pitch: a failure's band is sought that far.
  const double pitch_rad = constraints::tooth_pitch_rad(c), reach_rad = pitch_rad / (2.0 * n);
  r.allowed_failing_fraction = c.requirements.max_failing_alignment_fraction;
  for (int k = 0; k < n; ++k) {
    const double alignment_rad = constraints::pitch_alignment_rad(c, k, n);
    const model::EngagementResult e = sim.finish(*prefix, alignment_rad);
    if (e.outcome == model::Outcome::Engaged) {
      engaged_sum += *e.total_time_s;
      r.slowest_s = std::max(r.slowest_s, *e.total_time_s);
      ++r.engaged_alignments;
    } else {
      failed_sum += e.end_time_s;
      if (e.final_phase < model::Phase::GearIndexing) // decided before the alignment matters
        r.early_failure_depth = e.failure_margin ? std::clamp(-*e.failure_margin, 1e-12, 1.0) : 1.0;
      else {
        const constraints::AlignmentBand band = constraints::band_around(sim, *prefix, alignment_rad, e.outcome, reach_rad);
        r.failing_fraction += band.width_rad() / pitch_rad;
        // The alignment takes the time from beside its band, so the point's time does not jump
        // when a narrow band moves onto it.
        if (const std::optional<double> t = band.time_inside_s(alignment_rad)) {
          engaged_sum += *t;
          r.slowest_s = std::max(r.slowest_s, *t);
          ++r.bridged_alignments;
        }
      }
      if (r.failed_alignments++ == 0) r.outcome = e.outcome;
    }
  }
  const int timed = r.engaged_alignments + r.bridged_alignments;
  r.time_s = timed > 0 ? engaged_sum / timed : failed_sum / n;
  const std::string what = objective_ == Objective::Design ? "design shift " + shift_name(c) : "envelope " + r.point.label();
  r.evidence = evidence_of(what, c, sim.finish(*prefix));
  return r;
}

DesignEvaluation DesignEvaluator::evaluate(const model::Case& design) const {
  DesignEvaluation e;
  e.design = design;
  e.envelope = objective_ != Objective::Design;
  e.points.resize(points_.size());
  for (std::size_t i = 0; i < points_.size(); ++i) e.points[i] = run_point(design, i);
  if (!e.envelope) {
    e.shifts.push_back(e.points[0].evidence);
  } else {
    model::EngagementSimulator sim(design, *design_drag_);
    e.shifts.push_back(evidence_of("design shift " + shift_name(design), design, sim.simulate()));
  }
  if (severe_drag_) {
    const model::Case severe = constraints::at_operating_point(design, *design.requirements.severe_engine_speed_rad_s, design.oil.temperature_k);
    e.shifts.push_back(evidence_of("severe shift " + shift_name(design), severe, model::EngagementSimulator(severe, *severe_drag_).simulate()));
  }
  switch (objective_) {
    case Objective::Design: e.objective_s = e.points[0].time_s; break;
    case Objective::Mean:
      for (const PointResult& p : e.points) e.objective_s += p.point.weight * p.time_s;
      break;
    case Objective::Worst: e.objective_s = e.worst().time_s; break;
  }
  return e;
}

constraints::GearAssessment DesignEvaluator::recheck(const DesignEvaluation& e) const {
  constraints::GearAssessment a;
  a.design = e.design;
  a.map = map_;
  a.shifts = e.all_shifts();
  a.constraints = constraints::evaluate_all({a.design, a.map, a.shifts});
  const model::EngagementResult& design_shift = a.shifts.front().result;
  a.engagement_time_s = design_shift.total_time_s;
  // What `check` says of the design shift's tooth alignments, so the two verdicts agree; and
  // every point the optimiser evaluated.
  a.alignments = constraints::alignment_coverage(e.design);
  a.feasible = constraints::verdict_of(a);
  for (const PointResult& p : e.points) a.feasible = a.feasible && p.margin() >= 0;
  return a;
}

} // namespace syncopt::design
