#include "syncopt/constraints/assessment.hpp"

#include "syncopt/constraints/registry.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "syncopt/model/drag_torque.hpp"
#include "syncopt/model/oil.hpp"

namespace syncopt::constraints {

std::vector<ConstraintResult> evaluate_constraints(const model::Case& c, const std::vector<model::DragMapPoint>& map,
                                                   const std::vector<ShiftEvidence>& shifts) {
  return evaluate_all({c, map, shifts});
}

model::Case at_operating_point(const model::Case& c, double engine_rad_s, double oil_temperature_k) {
  model::Case shift = c;
  shift.operating.engine_speed_rad_s = engine_rad_s;
  shift.oil.temperature_k = oil_temperature_k;
  const bool moved = engine_rad_s != c.operating.engine_speed_rad_s || oil_temperature_k != c.oil.temperature_k;
  if (moved && shift.drag.model != model::DragModel::Constant) shift.operating.initial_slip_rad_s.reset();
  return shift;
}

std::string scope_text(const GearAssessment& a) {
  std::ostringstream os;
  os << std::defaultfloat;
  for (std::size_t i = 0; i < a.shifts.size(); ++i) {
    const ShiftEvidence& s = a.shifts[i];
    os << (i ? "; " : "") << s.what << " (" << std::llround(s.engine_speed_rpm) << " rpm, " << s.oil_temp_c << " degC)";
    if (i == 0)
      os << " over " << a.alignments.pitch_samples << " alignments of the pitch and the tip/flank extremes (bands from a scan of "
         << a.alignments.bands.scanned << ")";
  }
  std::vector<double> temps;
  std::set<int> previous;
  int points = 0;
  for (const model::DragMapPoint& p : a.map) {
    if (!p.valid) continue;
    ++points;
    previous.insert(p.previous_gear);
    const double t = p.oil_temperature_k - model::kCelsiusToKelvin;
    if (std::find(temps.begin(), temps.end(), t) == temps.end()) temps.push_back(t);
  }
  os << "; drag map: " << points << " points, " << previous.size() << (previous.size() == 1 ? " shift" : " shifts") << " at ";
  for (std::size_t i = 0; i < temps.size(); ++i) os << (i ? ", " : "") << temps[i];
  os << " degC";
  return os.str();
}

std::string shift_name(const model::Case& shift) {
  return std::to_string(shift.operating.previous_gear) + "-" + std::to_string(shift.gear.number);
}

ShiftEvidence evidence_of(std::string what, const model::Case& shift, model::EngagementResult result) {
  return {std::move(what), shift.operating.previous_gear, shift.operating.engine_speed_rad_s * model::kRpmPerRadS,
          shift.oil.temperature_k - model::kCelsiusToKelvin, std::move(result)};
}

std::vector<ShiftEvidence> simulate_design_shifts(const model::Case& c, double oil_temperature_k) {
  std::vector<ShiftEvidence> shifts;
  auto run = [&](double engine_rad_s, const std::string& what) {
    const model::Case shift = at_operating_point(c, engine_rad_s, oil_temperature_k);
    const auto drag = model::make_shift_drag(shift);
    model::EngagementSimulator sim(shift, *drag);
    shifts.push_back(evidence_of(what + " " + shift_name(shift), shift, sim.simulate())); // speed and temperature travel beside it
  };
  run(c.operating.engine_speed_rad_s, "design shift");
  if (c.requirements.severe_engine_speed_rad_s) run(*c.requirements.severe_engine_speed_rad_s, "severe shift");
  return shifts;
}

int AlignmentCoverage::engaged() const {
  return static_cast<int>(std::count_if(runs.begin(), runs.end(), [](const AlignmentRun& r) { return r.result.outcome == model::Outcome::Engaged; }));
}

int AlignmentCoverage::pitch_engaged() const {
  return static_cast<int>(std::count_if(runs.begin(), runs.begin() + pitch_samples,
                                        [](const AlignmentRun& r) { return r.result.outcome == model::Outcome::Engaged; }));
}

std::optional<double> AlignmentCoverage::mean_time_s() const {
  if (pitch_samples <= 0 || pitch_engaged() != pitch_samples) return std::nullopt;
  double sum = 0;
  for (int k = 0; k < pitch_samples; ++k) sum += *runs[static_cast<std::size_t>(k)].result.total_time_s;
  return sum / pitch_samples;
}

double tooth_pitch_rad(const model::Case& c) { return 2.0 * model::kPi / c.chamfer.teeth; }

double pitch_alignment_rad(const model::Case& c, int k, int n) { return (k + 0.5) * tooth_pitch_rad(c) / n; }

AlignmentCoverage alignment_coverage(const model::Case& c) {
  AlignmentCoverage cov;
  const auto drag = model::make_shift_drag(c);
  model::EngagementSimulator sim(c, *drag);
  const auto prefix = sim.run_to_indexing(); // phases 0-4 do not depend on the alignment
  const int n = c.requirements.check_alignments;
  cov.pitch_samples = n;
  for (int k = 0; k < n; ++k) {
    const double psi = pitch_alignment_rad(c, k, n);
    cov.runs.push_back({"pitch " + std::to_string(k + 1) + "/" + std::to_string(n), psi, sim.finish(*prefix, psi)});
  }
  // The flank extremes sit a thousandth of the flank's width beside the tip land.
  const double beside_tip_m = c.chamfer.tip_land_half_width_m + 1e-3 * (c.chamfer.gear_overlap_m - c.chamfer.tip_land_half_width_m);
  for (const auto& [what, offset_m] : {std::pair<const char*, double>{"tip on tip", 0.0}, {"flank beside the tip (+)", beside_tip_m},
                                       {"flank beside the tip (-)", -beside_tip_m}}) {
    const double psi = sim.alignment_for_offset(*prefix, offset_m);
    cov.runs.push_back({what, psi, sim.finish(*prefix, psi)});
  }
  const double pitch_rad = tooth_pitch_rad(c);
  cov.allowed_failing_fraction = c.requirements.max_failing_alignment_fraction;
  cov.bands = failing_bands(sim, *prefix, pitch_rad, c.requirements.alignment_scan);
  for (const AlignmentRun& run : cov.runs) {
    if (run.result.outcome == model::Outcome::Engaged) continue;
    const double psi = run.alignment_rad - pitch_rad * std::floor(run.alignment_rad / pitch_rad); // into [0, pitch)
    const auto inside = [&](const AlignmentBand& b) {
      return (psi >= b.from_rad && psi <= b.to_rad) || (psi + pitch_rad >= b.from_rad && psi + pitch_rad <= b.to_rad);
    };
    if (std::none_of(cov.bands.bands.begin(), cov.bands.bands.end(), inside))
      cov.bands.bands.push_back(band_around(sim, *prefix, psi, run.result.outcome, pitch_rad / c.requirements.alignment_scan));
  }
  return cov;
}

bool verdict_of(const GearAssessment& a) {
  bool feasible = !a.shifts.empty() && a.shifts.front().result.outcome == model::Outcome::Engaged && a.alignments.acceptable();
  for (const ConstraintResult& r : a.constraints) feasible = feasible && r.satisfied();
  return feasible;
}

model::Case over_drag_map_temperatures(const model::Case& c, const std::vector<double>& oil_temperatures_k) {
  model::Case scoped = c;
  if (!oil_temperatures_k.empty()) scoped.requirements.oil_temperatures_k = oil_temperatures_k;
  return scoped;
}

GearAssessment assess_gear(const model::Case& c, const std::vector<double>& oil_temperatures_k) {
  return assess_design(c,
                       model::drag_map(c, oil_temperatures_k.empty() ? c.requirements.oil_temperatures_k : oil_temperatures_k,
                                       c.requirements.map_speeds),
                       c.oil.temperature_k);
}

GearAssessment assess_design(const model::Case& c, std::vector<model::DragMapPoint> map, double oil_temperature_k) {
  GearAssessment a;
  a.design = c;
  a.map = std::move(map);
  a.shifts = simulate_design_shifts(c, oil_temperature_k);
  a.constraints = evaluate_constraints(c, a.map, a.shifts);
  const model::EngagementResult& design = a.shifts.front().result;
  a.engagement_time_s = design.total_time_s;
  a.alignments = alignment_coverage(at_operating_point(c, c.operating.engine_speed_rad_s, oil_temperature_k));
  a.feasible = verdict_of(a);
  return a;
}

} // namespace syncopt::constraints
