#pragma once
// An optimum as a drawing can state it: each geometry variable on its manufacturing grid (the
// design-variable table's step: 0.01 deg for angles, 0.1 mm for diameters), choosing among the grid points around the optimum the
// fastest one that the re-check still passes; an optimum on a constraint boundary (the cone angle
// on the lock limit) rounds to the side that keeps the margin.

#include <functional>
#include <vector>

#include "syncopt/design/synchroniser_problem.hpp"
#include "syncopt/parallel/cancellation.hpp"

namespace syncopt::design {

struct RoundedDesign {
  std::vector<double> x;       ///< the problem's variables, geometry on the grid
  DesignEvaluation evaluation; ///< of the rounded design
  bool feasible = false;       ///< re-checked; false: no grid point around the optimum passes
};

/// `cancel`, if given, is looked at before each grid point (parallel::Cancelled); `corner(k, n)`,
/// if given, is told before grid point k of n is evaluated.
RoundedDesign round_to_manufacturable(const SynchroniserProblem& problem, const std::vector<double>& x,
                                      const parallel::CancelToken* cancel = nullptr,
                                      const std::function<void(int k, int n)>& corner = {});

} // namespace syncopt::design
