#include "syncopt/constraints/thermal.hpp"

#include "syncopt/constraints/names.hpp"

#include <tuple>

namespace syncopt::constraints {

ConstraintResult thermal(const model::Case& c, const std::vector<ShiftEvidence>& shifts) {
  ConstraintResult r;
  r.name = names::kThermal;
  r.margin = 1.0;
  r.detail = "no engagement reached synchronism";
  bool first = true;
  for (const ShiftEvidence& s : shifts) {
    if (!model::given(s.result.sync_time_s)) continue;
    // The result reports per-surface values in J/mm^2 and W/mm^2; the limits are SI.
    const double work = s.result.specific_friction_work_j_mm2 * 1e6;
    const double power = s.result.mean_specific_friction_power_w_mm2 * 1e6;
    for (auto [value, limit, what, unit] :
         {std::tuple{work, c.requirements.max_specific_work_j_m2, "specific friction work", "J/m^2"},
          std::tuple{power, c.requirements.max_specific_power_w_m2, "mean specific friction power", "W/m^2"}}) {
      const double m = margin_of(value, limit);
      if (first || m < r.margin) {
        r.margin = m;
        r.value = value;
        r.limit = limit;
        r.unit = unit;
        r.detail = std::string(what) + " per cone surface, " + s.what;
        WorstPoint w;
        w.previous_gear = s.previous_gear;
        w.upshift = s.previous_gear < c.gear.number;
        w.engine_speed_rpm = s.engine_speed_rpm;
        w.oil_temp_c = s.oil_temp_c;
        w.what = s.what;
        r.worst = w;
        first = false;
      }
    }
  }
  return r;
}

} // namespace syncopt::constraints
