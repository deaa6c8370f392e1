#pragma once
// A measured trace made up: the model's engagement sampled at a rig's rate with seeded Gaussian
// noise on each channel. What the calibration tests fit, what the benchmarks measure solvers
// on, and what the README's example trace is (labelled as synthetic wherever it is shipped).

#include <map>
#include <string>
#include <vector>

#include "syncopt/calibration/measured_trace.hpp"
#include "syncopt/model/parameters.hpp"

namespace syncopt::calibration {

struct SyntheticTraceOptions {
  std::map<Channel, double> noise_sd; ///< per channel, in its unit; a channel not listed has none
  unsigned seed = 1;
  double rate_hz = 1000;
  double tail_s = 5e-3;      ///< samples after the engagement's end (the end state held)
  double rig_offset_s = 0;   ///< the rig's clock started this long before the command (its samples from its zero)
};

/// time_s, then `channels`: the CSV a rig would record of the case's engagement. The noise is
/// Box-Muller over std::mt19937 (the same numbers on every platform for a seed).
std::string synthetic_trace_csv(const model::Case& c, const std::vector<Channel>& channels, const SyntheticTraceOptions& options);

} // namespace syncopt::calibration
