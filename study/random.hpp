#pragma once
// Counter-based random numbers: each draw is a pure function of (seed, sample, stream), so a
// study's sample k is the same whichever thread, process or run draws it, and can be redrawn
// alone. The mixing is SplitMix64's finaliser (Steele, Lea & Flood 2014, "Fast splittable
// pseudorandom number generators"), applied to the three counters in turn.

#include <cstdint>

namespace syncopt::study {

/// Uniform in the open interval (0, 1), 53 random bits.
double uniform_open(std::uint64_t seed, std::uint64_t sample, std::uint64_t stream);

/// Phi(x), the standard normal distribution function.
double normal_cdf(double x);

/// Phi^-1(p) for p in (0, 1): Acklam's rational approximation refined by one Halley step
/// (relative error below 1e-15 over (1e-300, 1 - 1e-16)).
double normal_quantile(double p);

} // namespace syncopt::study
