#pragma once
// A burst of design shifts into the hot friction body (docs/model.md (M60)-(M61)): the case's
// lining gives the body, its heat share, the lining's limit and the burst; the simulated design
// shift gives each shift's heat and its friction flux.

#include "syncopt/life/ring_temperature.hpp"
#include "syncopt/model/engagement.hpp"
#include "syncopt/model/parameters.hpp"

namespace syncopt::life {

/// A lining with its hot body and a burst (lining.burst_shifts, lining.burst_interval_s).
bool burst_given(const model::Case& c);

struct DesignShiftBurst {
  int shifts = 0;
  double interval_s = 0;
  double oil_k = 0;          ///< the design shift's oil: the body's start and its sink
  double limit_k = 0;        ///< lining.max_temperature_c
  double heat_j = 0;         ///< into the body per shift: its share of the shift's cone work (all phases)
  double mean_flux_w_m2 = 0; ///< at a friction face over the slip: the share of W_sync / (n_c A t_sync)
  double slip_time_s = 0;    ///< t_sync
  double flash_k = 0;        ///< (M61) at that flux; 0 without lining.hot_body_effusivity_j_m2_k_s05
  BurstTemperatures temperatures;
};

/// Throws std::invalid_argument for a case without a burst (burst_given) or a design shift that
/// did not synchronise (a caller's bug: its own conditions judge it).
DesignShiftBurst design_shift_burst(const model::Case& c, const model::EngagementResult& design_shift);

} // namespace syncopt::life
