#pragma once
// The drag torque on the target gear as the simulator sees it: for one shift the engine and
// output speeds and the oil temperature are fixed, so the drag is a function of the slip
// dw = w_G - w_o alone (model.md section 6). A drag model builds one ShiftDrag per shift.

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "syncopt/model/dct_drag.hpp"
#include "syncopt/model/parameters.hpp"

namespace syncopt::model {

/// Signed drag torque on the gear [N m], positive when it accelerates the gear.
/// Implementations must be cheap, smooth in the slip and allocation-free: the simulator
/// calls torque_nm() in its right-hand side.
class ShiftDrag {
 public:
  virtual ~ShiftDrag() = default;
  virtual double torque_nm(double slip_rad_s) const = 0;
  /// The slip at which the free gear settles before the shift (nothing: the model cannot tell).
  virtual std::optional<double> equilibrium_slip_rad_s() const { return std::nullopt; }
  /// Why there is no equilibrium slip, naming the speeds and torques (empty when there is one).
  virtual std::string no_equilibrium_reason() const { return "the drag model gives no idle equilibrium for this shift"; }
  /// w_o, the speed of the output shaft carrying the gear (NaN: the model does not know it).
  virtual double output_speed_rad_s() const { return kNotGiven; }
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

/// drag.md's model for one shift at one oil temperature. torque_nm() interpolates a table of
/// the full model (cubic Hermite, 0.05 rad/s of idle-shaft speed between nodes) over the slips
/// an engagement visits; outside the table it evaluates the full model. A node is evaluated the
/// first time a lookup needs it (an engagement visits about half the table), and kept: the same
/// value it would have had if the table were built whole, whichever thread computes it.
class DctShiftDrag final : public ShiftDrag {
 public:
  DctShiftDrag(const Transmission& t, const Oil& oil, const DragComponents& on, int target, int previous,
               double engine_rad_s, double oil_temperature_k);
  double torque_nm(double slip_rad_s) const override;
  std::optional<double> equilibrium_slip_rad_s() const override { return equilibrium_slip_; }
  std::string no_equilibrium_reason() const override { return no_equilibrium_reason_; }
  double output_speed_rad_s() const override { return kinematics_.output_rad_s; }

  /// The full model, component by component (no table).
  DragBreakdown breakdown(double slip_rad_s) const;
  const ShiftKinematics& kinematics() const { return kinematics_; }
  double table_spacing_rad_s() const { return spacing_; }

 private:
  Transmission transmission_;
  Oil oil_;
  DragComponents on_;
  ShiftKinematics kinematics_;
  double temperature_k_;
  std::optional<double> equilibrium_slip_;
  std::string no_equilibrium_reason_;
  double node(int i) const;
  double first_ = 0, spacing_ = 1;
  int nodes_ = 0;
  std::unique_ptr<std::atomic<double>[]> values_; ///< NaN: not evaluated yet
};

/// The drag of the case's shift at its oil temperature, as its `drag.model` says.
std::unique_ptr<ShiftDrag> make_shift_drag(const Case& c);

/// Whether two cases give the same ShiftDrag (transmission, oil, drag setting, shift, engine
/// speed): a study that varies the synchroniser can build the drag table once.
bool same_shift_drag(const Case& a, const Case& b);

/// The case's initial slip: as given, else the drag model's idle equilibrium (nothing: neither).
std::optional<double> initial_slip_rad_s(const Case& c, const ShiftDrag& drag);

} // namespace syncopt::model
