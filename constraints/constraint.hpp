#pragma once
// What every constraint module returns: a signed margin (positive = satisfied) as a fraction of
// its limit, so margins compare across constraints; the value and the limit; for constraints
// over the drag map the worst operating point; for closed-form constraints the gradient of the
// margin with respect to the design variables.

#include <array>
#include <optional>
#include <string>

#include "syncopt/model/parameters.hpp"

namespace syncopt::constraints {

using model::DesignVariable;

/// d margin / d (each design variable, SI); entries a constraint does not set are zero.
struct Gradient {
  std::array<double, model::kDesignVariableCount> d{};
  double& operator[](model::DesignVariable v) { return d[model::index_of(v)]; }
  double operator[](model::DesignVariable v) const { return d[model::index_of(v)]; }
  double operator[](std::size_t i) const { return d[i]; }
};


/// An operating point of the drag map, or a named shift.
struct WorstPoint {
  int previous_gear = 0;
  bool upshift = false;
  double engine_speed_rpm = 0;
  double oil_temp_c = 0;
  std::string what; ///< e.g. "design shift", "kick-down at 5000 rpm"
};

struct ConstraintResult {
  std::string name;
  double margin = 0;  ///< (limit - value) / limit for "value <= limit"
  double value = 0;
  double limit = 0;
  std::string unit;   ///< of value and limit
  std::string detail; ///< which sub-condition, which friction end
  std::string condition; ///< the sub-condition's key where a constraint has several (geometry)
  std::optional<WorstPoint> worst;
  std::optional<Gradient> gradient;
  bool satisfied() const { return margin >= 0; }
};

/// (limit - value) / |limit|, the common margin of "value <= limit".
inline double margin_of(double value, double limit) { return (limit - value) / std::abs(limit); }

} // namespace syncopt::constraints
