#include "model/drag_torque.hpp"

#include <stdexcept>

namespace syncopt::model {

std::unique_ptr<ShiftDrag> make_shift_drag(const Case& c) {
  if (c.drag.model == "constant")
    return std::make_unique<ConstantOpposingDrag>(c.drag.constant_torque_nm, c.operating.initial_slip_rad_s);
  throw std::invalid_argument("drag.model = \"" + c.drag.model + "\" is not implemented");
}

} // namespace syncopt::model
