#include "syncopt/commands/transmission_check.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <sstream>

#include "syncopt/common/text.hpp"
#include "syncopt/constraints/closed_form.hpp"
#include "syncopt/model/drag_map.hpp"
#include "syncopt/model/oil.hpp"
#include "syncopt/parallel/work_pool.hpp"

namespace syncopt::commands {
namespace {

constexpr double kSpeedRoundingRadS = 10 * model::kRadSPerRpm; // envelope speeds to 10 rpm: labels read as rpm

std::string time_ms(double s) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(1);
  os << s * 1e3 << " ms";
  return os.str();
}

// The hot and cold rule of the envelope objectives (docs/decisions.md, "Robust design"), in words.
std::string acceptance_text(const model::Case& c) {
  const model::OperatingEnvelope& e = c.envelope;
  std::ostringstream os;
  os << "every point (shift x engine speed x friction corner) engages at each of its " << e.alignments
     << " tooth alignments within " << time_ms(e.time_limit_s.value_or(c.solver.max_time_s))
     << (e.time_limit_s ? " (envelope.time_limit_ms)" : " (solver.max_time_ms; the case sets no envelope.time_limit_ms)");
  if (e.cold_below_k && e.cold_time_limit_s)
    os << ", below " << common::readable_number(*e.cold_below_k - model::kCelsiusToKelvin) << " degC (envelope.cold_below_c) within "
       << time_ms(*e.cold_time_limit_s) << " (envelope.cold_time_limit_ms)";
  os << "; and every constraint of the registry holds over the design shift and the drag map (check's verdict)";
  return os.str();
}

} // namespace

SideShifts side_shifts(const model::Transmission& t, int gear, const DutyResult& duty) {
  SideShifts s;
  const std::vector<int> possible = model::previous_gears(t, gear);
  const bool has_up = std::any_of(possible.begin(), possible.end(), [&](int p) { return p < gear; });
  const bool has_down = std::any_of(possible.begin(), possible.end(), [&](int p) { return p > gear; });
  struct Bin {
    double from = 0, sum = 0;
    int count = 0;
  };
  std::vector<Bin> bins;
  for (std::size_t k = 0; k < duty.count.engagements.size(); ++k) {
    const duty::SynchroniserEngagement& e = duty.count.engagements[k];
    if (e.gear != gear) continue;
    if (e.engaged_gear == 0 || (!has_up && !has_down)) {
      ++s.from_neutral;
      continue;
    }
    // (M44): the direction the DCT has; a skip shift as the adjacent shift of its direction.
    bool up = e.engaged_gear < gear;
    if (up && !has_up) up = false;
    if (!up && !has_down) up = true;
    (up ? s.up : s.down) += 1;
    if (e.engaged_gear != (up ? gear - 1 : gear + 1)) ++s.other_shift;
    if (duty.loads.at(k).from_other_side) {
      (up ? s.up_crossings : s.down_crossings) += 1;
      s.crossing_from = e.released_gear;
    }
    const double w = duty.loads.at(k).engine_speed_rad_s;
    const double from = std::floor(w / kSpeedBinRadS) * kSpeedBinRadS;
    auto it = std::find_if(bins.begin(), bins.end(), [&](const Bin& b) { return b.from == from; });
    if (it == bins.end()) it = bins.insert(bins.end(), Bin{from, 0, 0});
    it->sum += w;
    it->count += 1;
  }
  std::sort(bins.begin(), bins.end(), [](const Bin& a, const Bin& b) { return a.from < b.from; });
  for (const Bin& b : bins) {
    s.engine_speeds_rad_s.push_back(std::round(b.sum / b.count / kSpeedRoundingRadS) * kSpeedRoundingRadS);
    s.speed_weights.push_back(b.count);
  }
  return s;
}

model::Case with_cycle_envelope(const model::Case& c, const SideShifts& s, const cases::CaseSet& set) {
  if (s.simulated() == 0) return c;
  model::Case out = c;
  model::OperatingEnvelope& e = out.envelope;
  // (M47): a direction starts where most of its engagements start; the other gear's engaged
  // position is its travel (M38) before neutral, beyond the detent.
  e.upshift_start = e.downshift_start = model::ShiftStart{};
  if (s.crossing_from != 0) {
    const model::Case& other = set.gear(s.crossing_from);
    const model::ShiftStart across{s.crossing_from, -std::max(constraints::sleeve_travel_m(other), c.detent.travel_m)};
    if (2 * s.up_crossings > s.up) e.upshift_start = across;
    if (2 * s.down_crossings > s.down) e.downshift_start = across;
  }
  e.engine_speeds_rad_s = s.engine_speeds_rad_s;
  e.speed_weights = s.speed_weights;
  if (s.up > 0 && s.down > 0) {
    e.shifts = model::ShiftSelection::Both;
    e.upshift_weight = static_cast<double>(s.up) / s.simulated();
  } else {
    e.shifts = s.up > 0 ? model::ShiftSelection::Up : model::ShiftSelection::Down;
  }
  return out;
}

TransmissionCheckResult::Counts TransmissionCheckResult::counts() const {
  Counts n;
  for (const TransmissionSide& s : sides) n.simulated += s.shifts.simulated(), n.crossing += s.shifts.crossings(), n.from_neutral += s.shifts.from_neutral;
  return n;
}

TransmissionCheckResult check_transmission(const cases::CaseSet& set, const TransmissionCheckOptions& options, const RunControl& run) {
  if (const std::optional<OptionsError> p = options.problem()) throw *p;
  const model::Case& front = set.gears.front();
  if (front.envelope.oil_temperatures_k.empty())
    throw OptionsError("cycle", "the case " + set.source + " has no [envelope] oil_temps_c: the transmission is judged at the "
                                "envelope's temperatures, with its time limits and friction corners (docs/model.md section 16)");
  TransmissionCheckResult out;
  out.source = set.source;
  RunControl quiet;
  quiet.cancel = run.cancel;
  out.duty = duty(set, options.duty, quiet);
  out.temperatures_k = front.envelope.oil_temperatures_k;
  out.acceptance = acceptance_text(front);
  int simulated = 0;
  for (const model::Case& c : set.gears) {
    TransmissionSide side;
    side.gear = c.gear.number;
    side.shaft = c.transmission.shaft_of(side.gear);
    if (const cases::Synchroniser* s = set.synchroniser_of(side.gear)) side.synchroniser = s->name;
    side.shifts = side_shifts(c.transmission, side.gear, out.duty);
    side.cycle_envelope = side.shifts.simulated() > 0;
    side.scoped = with_cycle_envelope(c, side.shifts, set);
    if (side.scoped.envelope.empty())
      throw OptionsError("cycle", "gear " + std::to_string(side.gear) + " has no envelope to judge it over: the cycle never engages it "
                                  "and the case sets no envelope.engine_speeds_rpm");
    simulated += side.shifts.simulated();
    out.sides.push_back(std::move(side));
  }
  for (TransmissionSide& s : out.sides) s.weight = simulated > 0 ? static_cast<double>(s.shifts.simulated()) / simulated : 0;

  std::mutex lock;
  std::size_t done = 0;
  const std::size_t n = out.sides.size();
  if (run.progress) run.progress(0, n, "");
  parallel::run_parallel(n, run.threads, [&](std::size_t i) {
    if (run.cancel) run.cancel->throw_if_cancelled();
    TransmissionSide& s = out.sides[i];
    const design::DesignEvaluator evaluator(s.scoped, design::Objective::Mean);
    s.evaluation = evaluator.evaluate(s.scoped);
    s.assessment = evaluator.recheck(s.evaluation);
    if (run.progress) {
      std::lock_guard<std::mutex> hold(lock);
      run.progress(++done, n, "gear " + std::to_string(s.gear) + " done");
    }
  });

  double worst = -1;
  for (std::size_t i = 0; i < out.sides.size(); ++i) {
    TransmissionSide& s = out.sides[i];
    for (double temperature : out.temperatures_k) {
      SideCell cell;
      cell.oil_temperature_k = temperature;
      double weight = 0, weighted = 0;
      for (const design::PointResult& p : s.evaluation.points) {
        if (p.point.oil_temperature_k != temperature) continue;
        cell.cold = p.point.cold;
        cell.time_limit_s = p.point.time_limit_s;
        ++cell.points;
        if (p.margin() >= 0) ++cell.engaged_points;
        else if (cell.failing.empty())
          cell.failing = p.point.label() + ": " + std::string(model::name_of(p.outcome)) +
                         (p.outcome == model::Outcome::Engaged ? ", slowest " + time_ms(p.slowest_s) + " over " + time_ms(p.point.time_limit_s) : "");
        weight += p.point.weight;
        weighted += p.point.weight * p.time_s;
        cell.worst_time_s = std::max(cell.worst_time_s, p.slowest_s);
        if (s.cycle_envelope && p.slowest_s > worst) {
          worst = p.slowest_s;
          out.worst_side = static_cast<int>(i);
          out.worst_point = p.point.label();
          out.worst_time_s = p.slowest_s;
        }
      }
      cell.mean_time_s = weight > 0 ? weighted / weight : 0;
      s.cells.push_back(cell);
    }
    // (M45): the sides' means weighted by the cycle's simulated engagements.
    out.mean_time_s += s.weight * s.mean_time_s();
    out.feasible = out.feasible && s.assessment.feasible;
  }
  for (const cases::Synchroniser& sync : set.synchronisers) {
    SynchroniserVerdict v;
    v.name = sync.name;
    v.gears = sync.gears;
    v.package_margin = 1e300;
    for (const TransmissionSide& s : out.sides) {
      if (std::find(sync.gears.begin(), sync.gears.end(), s.gear) == sync.gears.end()) continue;
      v.feasible = v.feasible && s.assessment.feasible;
      for (const constraints::ConstraintResult& r : s.assessment.constraints)
        if (r.name == "package" && r.margin < v.package_margin) v.package_margin = r.margin, v.package_gear = s.gear;
    }
    out.synchronisers.push_back(v);
  }
  return out;
}

} // namespace syncopt::commands
