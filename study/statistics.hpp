#pragma once
// The statistics of a study's summary, each as its textbook defines it (the tests evaluate them
// by hand).

#include <cstdint>
#include <vector>

namespace syncopt::study {

struct Interval {
  double low = 0, high = 0;
};

/// Wilson's score interval for a binomial proportion, successes of n (Wilson 1927; Agresti &
/// Coull 1998): sound at 0 and n successes, where the normal approximation is not. z: 95 %.
Interval wilson_interval(std::uint64_t successes, std::uint64_t n, double z = 1.959963984540054);

/// The p-quantile of sorted data, Hyndman & Fan's type 7 (R's and NumPy's default): linear
/// between order statistics, x[(n-1)p]. NaN for no data.
double quantile_of_sorted(const std::vector<double>& sorted, double p);

/// Ranks 1..n, ties given their mean rank.
std::vector<double> mid_ranks(const std::vector<double>& x);

/// Spearman's rank correlation: Pearson's correlation of the mid-ranks. NaN when either
/// variable is constant or there are fewer than 2 pairs.
double spearman(const std::vector<double>& x, const std::vector<double>& y);

} // namespace syncopt::study
