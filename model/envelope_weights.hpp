#pragma once
// The weights of an operating envelope's points (the case's [envelope], docs/decisions.md "Robust
// design"): a point's weight is its shift's share times its temperature's and its speed's share,
// each axis normalised to sum to 1 on its own, so that scaling one axis by any constant changes
// nothing and tiny weights on several axes cannot underflow to a zero product.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "syncopt/model/parameters.hpp"

namespace syncopt::model {

/// Envelope points at most (shifts x temperatures x speeds x friction corners): one design
/// evaluation simulates each of them at every alignment.
inline constexpr std::size_t kMaxEnvelopePoints = 2048;
/// Envelope engagements at most per design evaluation (points x envelope.alignments).
inline constexpr std::size_t kMaxEnvelopeEngagements = 16384;

struct EnvelopeShift {
  int previous_gear = 0;
  bool upshift = false;
  double weight = 0; ///< share of the shifts into the gear (envelope.shifts, envelope.upshift_weight)
};

/// The shifts into c's gear that the envelope covers, where the DCT has them.
std::vector<EnvelopeShift> envelope_shifts(const Case& c);

/// An axis's weights divided by their sum; none given: `count` equal shares.
std::vector<double> normalised_weights(const std::vector<double>& weights, std::size_t count);

/// Friction corners the envelope takes (envelope.friction): 1, 2 or 3.
std::size_t envelope_corner_count(const Case& c);

struct EnvelopeProblem {
  std::string key;     ///< the case key to blame
  std::string message; ///< why, with the numbers
};

/// Why the envelope cannot be evaluated as given (no shift into the gear, every point's weight
/// zero, a point's weight underflowing, too many points); nullopt when it can, or has no envelope.
std::optional<EnvelopeProblem> envelope_problem(const Case& c);

} // namespace syncopt::model
