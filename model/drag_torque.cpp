#include "syncopt/model/drag_torque.hpp"
#include "syncopt/common/input_error.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <type_traits>
#include <sstream>
#include <stdexcept>

#include "syncopt/model/oil.hpp"

namespace syncopt::model {

DctShiftDrag::DctShiftDrag(const Transmission& t, const Oil& oil, const DragComponents& on, int target, int previous,
                           double engine_rad_s, double oil_temperature_k)
    : transmission_(t), oil_(oil), on_(on), kinematics_(shift_kinematics(t, target, previous, engine_rad_s)),
      temperature_k_(oil_temperature_k) {
  const double idle = idle_shaft_speed_rad_s(t, oil, on, kinematics_, oil_temperature_k);
  if (given(idle)) equilibrium_slip_ = kinematics_.slip_of(t, idle);
  if (!given(idle)) {
    // The bisection's bracket [0, 2 w_e]: the shaft drag has one sign at both ends.
    const double hi = 2.0 * kinematics_.engine_rad_s, to_rpm = kRpmPerRadS;
    std::ostringstream why;
    why << "no idle equilibrium of the free input shaft: its drag torque is "
        << gear_drag(t, oil, on, kinematics_, 0.0, oil_temperature_k).total() << " N m at 0 rpm and "
        << gear_drag(t, oil, on, kinematics_, hi, oil_temperature_k).total() << " N m at " << hi * to_rpm
        << " rpm (twice the engine speed), the same sign, so no shaft speed in between is at rest (gear " << target
        << ", from gear " << previous << ", engine " << engine_rad_s * to_rpm << " rpm, oil "
        << oil_temperature_k - kCelsiusToKelvin << " degC); give operating.initial_slip_rad_s to simulate anyway";
    no_equilibrium_reason_ = why.str();
  }
  // The table covers the synchronisation path and the slip the unblocking and indexing add.
  const double start = equilibrium_slip_.value_or(0.0);
  const double pad = 0.25 * std::abs(start) + 20.0;
  const double lo = std::min(start, 0.0) - pad, hi = std::max(start, 0.0) + pad;
  constexpr double kShaftSpacingRadS = 0.05; // resolves the 0.5 rad/s smoothed signs
  constexpr int kMaxNodes = 40001;
  spacing_ = std::max(kShaftSpacingRadS / t.gear_ratios.at(target - 1), (hi - lo) / (kMaxNodes - 1));
  nodes_ = static_cast<int>(std::ceil((hi - lo) / spacing_)) + 1;
  first_ = lo;
  values_ = std::make_unique<std::atomic<double>[]>(static_cast<std::size_t>(nodes_));
  for (int i = 0; i < nodes_; ++i) values_[i].store(kNotGiven, std::memory_order_relaxed);
}

double DctShiftDrag::node(int i) const {
  // Relaxed is enough: a node's value is a pure function of i, so two threads that both find it
  // missing store the same bits.
  double v = values_[i].load(std::memory_order_relaxed);
  if (std::isnan(v)) {
    v = breakdown(first_ + i * spacing_).total();
    values_[i].store(v, std::memory_order_relaxed);
  }
  return v;
}

DragBreakdown DctShiftDrag::breakdown(double slip_rad_s) const {
  return gear_drag(transmission_, oil_, on_, kinematics_, kinematics_.shaft_of(transmission_, slip_rad_s), temperature_k_);
}

double DctShiftDrag::torque_nm(double slip_rad_s) const {
  const double u = (slip_rad_s - first_) / spacing_;
  const int i = static_cast<int>(std::floor(u));
  if (i < 1 || i >= nodes_ - 2) return breakdown(slip_rad_s).total();
  // Cubic Hermite with central-difference slopes (Catmull-Rom): C1 and exact for cubics.
  const double s = u - i;
  const double before = node(i - 1), p0 = node(i), p1 = node(i + 1), after = node(i + 2);
  const double m0 = 0.5 * (p1 - before), m1 = 0.5 * (after - p0);
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * p1 + (s3 - s2) * m1;
}

std::unique_ptr<ShiftDrag> make_shift_drag(const Case& c) {
  switch (c.drag.model) {
    case DragModel::Constant:
      // The case loader requires the slip with a constant drag: its sign is the drag's.
      if (!c.operating.initial_slip_rad_s)
        throw common::InputError("", "drag.model = \"constant\" needs operating.initial_slip_rad_s (no drag model to find the idle speed from)");
      return std::make_unique<ConstantOpposingDrag>(c.drag.constant_torque_nm, *c.operating.initial_slip_rad_s);
    case DragModel::Full:
      return std::make_unique<DctShiftDrag>(c.transmission, c.oil, c.drag.components, c.gear.number,
                                            c.operating.previous_gear, c.operating.engine_speed_rad_s, c.oil.temperature_k);
  }
  throw std::logic_error("drag.model has no implementation");
}

bool same_shift_drag(const Case& a, const Case& b) {
  return a.oil == b.oil && a.transmission == b.transmission && a.drag == b.drag && a.gear.number == b.gear.number &&
         a.operating.previous_gear == b.operating.previous_gear &&
         a.operating.engine_speed_rad_s == b.operating.engine_speed_rad_s &&
         a.operating.initial_slip_rad_s == b.operating.initial_slip_rad_s;
}

std::optional<double> initial_slip_rad_s(const Case& c, const ShiftDrag& drag) {
  return c.operating.initial_slip_rad_s ? c.operating.initial_slip_rad_s : drag.equilibrium_slip_rad_s();
}

} // namespace syncopt::model
