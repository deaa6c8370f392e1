#pragma once
// The drag torque on the target gear as the simulator sees it: for one shift the engine and
// output speeds and the oil temperature are fixed, so the drag is a function of the slip
// dw = w_G - w_o alone (model.md section 6). A drag model builds one ShiftDrag per shift.

#include <memory>

#include "model/parameters.hpp"

namespace syncopt::model {

/// Signed drag torque on the gear [N m], positive when it accelerates the gear.
/// Implementations must be cheap, smooth in the slip and allocation-free: the simulator
/// calls torque_nm() in its right-hand side.
class ShiftDrag {
 public:
  virtual ~ShiftDrag() = default;
  virtual double torque_nm(double slip_rad_s) const = 0;
};

/// The design rule the paper cites (Lechner & Naunheimer: "of the order of 2 N m"): a torque
/// of fixed magnitude that always opposes synchronisation. It pushes the slip away from zero
/// in the direction of the initial slip's sign s, T_D = s |T|, so T_D,opp = s T_D = |T|.
class ConstantOpposingDrag final : public ShiftDrag {
 public:
  ConstantOpposingDrag(double magnitude_nm, double initial_slip_rad_s)
      : torque_nm_(initial_slip_rad_s < 0 ? -magnitude_nm : magnitude_nm) {}
  double torque_nm(double /*slip_rad_s*/) const override { return torque_nm_; }

 private:
  double torque_nm_;
};

/// The drag of the case's shift, as its `drag.model` says.
std::unique_ptr<ShiftDrag> make_shift_drag(const Case& c);

} // namespace syncopt::model
