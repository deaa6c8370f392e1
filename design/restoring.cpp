#include "design/restoring.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace syncopt::design {
namespace {

constexpr double kDeg = model::kPi / 180;

// Walks one family of changes in order and returns the first that makes the gear feasible.
template <typename Apply>
RestoringChange first_feasible(const model::Case& c, const std::vector<model::DragMapPoint>& map, double t_k, int steps, Apply apply) {
  for (int i = 1; i <= steps; ++i) {
    model::Case candidate = c;
    std::string label;
    if (!apply(candidate, i, label)) break;
    const constraints::GearAssessment a = constraints::assess_design(candidate, map, t_k);
    if (a.feasible) return {label, true, a.engagement_time_s};
  }
  return {};
}

} // namespace

std::vector<std::string> failing_checks(const constraints::GearAssessment& a) {
  std::vector<std::string> out;
  for (const auto& r : a.constraints)
    if (!r.satisfied()) out.push_back(r.name);
  if (a.shifts.front().result.outcome != model::Outcome::Engaged)
    out.push_back(std::string("simulation: ") + model::name_of(a.shifts.front().result.outcome));
  return out;
}

std::vector<RestoringChange> restoring_changes(const model::Case& c, const std::vector<model::DragMapPoint>& map, double t_k) {
  std::vector<RestoringChange> fixes;
  const model::DesignBounds& b = c.bounds;
  // More cones (single -> double -> triple).
  RestoringChange cones = first_feasible(c, map, t_k, 2, [](model::Case& d, int i, std::string& label) {
    d.cone.count += i;
    label = "cone.count = " + std::to_string(d.cone.count);
    return d.cone.count <= 3;
  });
  if (!cones.found) cones.change = "more cones: none up to a triple cone";
  fixes.push_back(cones);
  // A more acute chamfer, 1 deg at a time, down to its bound.
  RestoringChange chamfer = first_feasible(c, map, t_k, 40, [&](model::Case& d, int i, std::string& label) {
    d.chamfer.angle_rad -= i * kDeg;
    std::ostringstream os;
    os << "chamfer.angle_deg = " << std::round(d.chamfer.angle_rad / kDeg * 10) / 10;
    label = os.str();
    return d.chamfer.angle_rad >= b.min(model::DesignVariable::ChamferAngle) - 1e-9;
  });
  if (!chamfer.found) chamfer.change = "more acute chamfer: none down to the bound";
  fixes.push_back(chamfer);
  // A blunter chamfer, for a ring that unblocks early (or a chamfer below its bound).
  RestoringChange blunter = first_feasible(c, map, t_k, 40, [&](model::Case& d, int i, std::string& label) {
    d.chamfer.angle_rad += i * kDeg;
    std::ostringstream os;
    os << "chamfer.angle_deg = " << std::round(d.chamfer.angle_rad / kDeg * 10) / 10;
    label = os.str();
    return d.chamfer.angle_rad <= b.max(model::DesignVariable::ChamferAngle) + 1e-9;
  });
  if (!blunter.found) blunter.change = "blunter chamfer: none up to the bound";
  fixes.push_back(blunter);
  // A larger cone, 2 mm of diameter at a time, the chamfer pitch radius keeping its ratio.
  RestoringChange cone = first_feasible(c, map, t_k, 60, [&](model::Case& d, int i, std::string& label) {
    const double ratio = d.chamfer.pitch_radius_m / d.cone.mean_radius_m;
    d.cone.mean_radius_m += i * 1e-3;
    d.chamfer.pitch_radius_m = ratio * d.cone.mean_radius_m;
    std::ostringstream os;
    os << "cone.mean_diameter_mm = " << d.cone.mean_radius_m * 2e3 << " (chamfer.pitch_diameter_mm = "
       << d.chamfer.pitch_radius_m * 2e3 << ")";
    label = os.str();
    return d.cone.mean_radius_m <= b.max(model::DesignVariable::ConeRadius) + 1e-9 && d.chamfer.pitch_radius_m <= b.max(model::DesignVariable::ChamferRadius) + 1e-9;
  });
  if (!cone.found) cone.change = "larger cone: none up to the bounds";
  fixes.push_back(cone);
  // A larger chamfer pitch circle alone, 2 mm of diameter at a time: more index torque for the
  // same force, up to the package and the radius-ratio limit.
  RestoringChange pitch = first_feasible(c, map, t_k, 60, [&](model::Case& d, int i, std::string& label) {
    d.chamfer.pitch_radius_m += i * 1e-3;
    std::ostringstream os;
    os << "chamfer.pitch_diameter_mm = " << d.chamfer.pitch_radius_m * 2e3;
    label = os.str();
    return d.chamfer.pitch_radius_m <= b.max(model::DesignVariable::ChamferRadius) + 1e-9 &&
           d.chamfer.pitch_radius_m <= b.radius_ratio_max * d.cone.mean_radius_m + 1e-9;
  });
  if (!pitch.found) pitch.change = "larger chamfer pitch circle: none up to the bounds";
  fixes.push_back(pitch);
  if (!cones.found && !chamfer.found && !blunter.found && !cone.found && !pitch.found) {
    // All three at their limits together: does any design in the bounds restore it?
    model::Case extreme = c;
    extreme.cone.count = 3;
    extreme.chamfer.angle_rad = b.min(model::DesignVariable::ChamferAngle);
    const double ratio = std::min(b.radius_ratio_max, b.max(model::DesignVariable::ChamferRadius) / b.max(model::DesignVariable::ConeRadius));
    extreme.cone.mean_radius_m = b.max(model::DesignVariable::ConeRadius);
    extreme.chamfer.pitch_radius_m = ratio * b.max(model::DesignVariable::ConeRadius);
    const constraints::GearAssessment a = constraints::assess_design(extreme, map, t_k);
    RestoringChange all;
    all.found = a.feasible;
    all.engagement_time_s = a.engagement_time_s;
    std::ostringstream os;
    os << "all three at their limits (triple cone, chamfer " << b.min(model::DesignVariable::ChamferAngle) / kDeg << " deg, cone "
       << b.max(model::DesignVariable::ConeRadius) * 2e3 << " mm): " << (a.feasible ? "restores it" : "does not restore it");
    if (!a.feasible) {
      const constraints::ConstraintResult* worst = nullptr;
      for (const auto& r : a.constraints)
        if (!worst || r.margin < worst->margin) worst = &r;
      os << "; " << worst->name << " still needs " << std::setprecision(3) << worst->value / worst->limit
         << " x its limit (reduce the drag, e.g. evacuate the open clutch)";
    }
    all.change = os.str();
    fixes.push_back(all);
  }
  return fixes;
}

} // namespace syncopt::design
