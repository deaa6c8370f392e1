#include "syncopt/calibration/synthetic_trace.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <sstream>

#include "syncopt/common/enum_names.hpp"
#include "syncopt/common/text.hpp"
#include "syncopt/model/drag_torque.hpp"
#include "syncopt/model/engagement.hpp"

namespace syncopt::calibration {
namespace {

// A standard normal draw from two of the generator's words: std::normal_distribution's
// algorithm is the library's choice, this one is ours.
class Normal {
 public:
  explicit Normal(unsigned seed) : rng_(seed) {}
  double operator()() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = (static_cast<double>(rng_()) + 1.0) / 4294967296.0; // (0, 1]
    const double u2 = static_cast<double>(rng_()) / 4294967296.0;         // [0, 1)
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2 * std::numbers::pi * u2);
    has_spare_ = true;
    return r * std::cos(2 * std::numbers::pi * u2);
  }

 private:
  std::mt19937 rng_;
  double spare_ = 0;
  bool has_spare_ = false;
};

} // namespace

std::string synthetic_trace_csv(const model::Case& c, const std::vector<Channel>& channels, const SyntheticTraceOptions& options) {
  const auto drag = model::make_shift_drag(c);
  model::EngagementSimulator probe(c, *drag);
  const double end_s = probe.simulate().end_time_s;
  model::SimulationOptions sampling;
  sampling.record_trace = true;
  // On the rig's clock from its zero: before the command the state is the initial one.
  std::vector<double> rig_times;
  for (long k = 0; static_cast<double>(k) / options.rate_hz <= end_s + options.tail_s + options.rig_offset_s && k < static_cast<long>(kMaxSamples); ++k) {
    rig_times.push_back(static_cast<double>(k) / options.rate_hz);
    sampling.sample_times_s.push_back(std::max(0.0, rig_times.back() - options.rig_offset_s));
  }
  model::EngagementSimulator simulator(c, *drag, sampling);
  const model::EngagementResult r = simulator.simulate();
  Normal normal(options.seed);
  std::ostringstream os;
  os << "time_s";
  for (Channel ch : channels) os << "," << common::name_of(ch);
  os << "\n";
  for (std::size_t k = 0; k < r.trace.size(); ++k) {
    const model::TraceSample& s = r.trace[k];
    os << common::shortest_number(rig_times[k]);
    for (Channel ch : channels) {
      const auto sd = options.noise_sd.find(ch);
      const double noise = sd == options.noise_sd.end() ? 0.0 : sd->second * normal();
      char digits[32]; // six significant digits, as a rig's logger writes them (far finer than the noise)
      std::snprintf(digits, sizeof digits, "%.6g", spec_of(ch).simulated(s) + noise);
      os << "," << digits;
    }
    os << "\n";
  }
  return os.str();
}

} // namespace syncopt::calibration
