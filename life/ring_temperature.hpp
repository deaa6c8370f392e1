#pragma once
// The friction bodies' temperatures over repeated shifts (docs/model.md section 18, (M54)-(M56)):
// a lumped body heated by each shift's share of the work and cooled to the oil between shifts,
// and the flash rise of a shift's own friction power over that bulk at the surface of a
// semi-infinite body (valid while the heat has not crossed the wall: penetration_depth_m).

#include <optional>
#include <vector>

namespace syncopt::life {

/// A friction body as one temperature: its heat capacity m c and its conductance h A to the oil.
struct LumpedBody {
  double heat_capacity_j_k = 0;
  double conductance_w_k = 0;
  double time_constant_s() const { return heat_capacity_j_k / conductance_w_k; }
};

/// The bulk temperature just after each heat pulse Q_k at time t_k (times increasing), from the
/// oil temperature before the first (M54). Throws std::invalid_argument for lists of unequal
/// length, times that do not increase, a body without capacity or conductance.
std::vector<double> bulk_after_pulses(const LumpedBody& body, double oil_k, const std::vector<double>& times_s, const std::vector<double>& heats_j);

/// The steady peak of equal pulses Q every dt (M55): T_oil + (Q / C) / (1 - exp(-dt / tau)).
double periodic_peak_k(const LumpedBody& body, double oil_k, double heat_j, double interval_s);

/// The flash rise over the bulk at the end of each sample of a surface heat flux q(t) held
/// piecewise constant on [t_i, t_i+1) (M56): Duhamel's integral of the semi-infinite body,
/// dT(t) = 2 / sqrt(pi) / e * sum_i q_i (sqrt(t - t_i) - sqrt(max(t - t_i+1, 0))), with e = sqrt(k rho c)
/// the effusivity. `times_s` has one more entry than `flux_w_m2` (each interval's ends).
std::vector<double> flash_rise_k(const std::vector<double>& times_s, const std::vector<double>& flux_w_m2, double effusivity_w_s05_m2k);

/// sqrt(kappa t): how deep the heat of a pulse of length t has reached; the semi-infinite
/// estimate holds while it is below the wall.
double penetration_depth_m(double diffusivity_m2_s, double duration_s);

/// The flash peak of a shift whose flux falls linearly from 2 q_mean to 0 over its slip time t_s
/// (constant cone torque, slip falling to synchronism): (M56) in closed form,
/// dT(t) = 2 q_mean / (e sqrt(pi)) (2 sqrt(t) - 4/3 t^1.5 / t_s), largest at t_s / 2 (M61).
double falling_flux_flash_peak_k(double mean_flux_w_m2, double duration_s, double effusivity);

/// One shift of a burst: the body's bulk just before it and just after its heat, and the surface's
/// peak during it, the larger of the bulk after and the bulk before plus the flash (M60).
struct BurstShift {
  double bulk_before_k = 0;
  double bulk_after_k = 0;
  double peak_k = 0;
};

/// N equal shifts every dt from the oil temperature (M54), each heating the body by Q and
/// flashing its face flash_k over the bulk it found.
struct BurstTemperatures {
  std::vector<BurstShift> shifts;
  double peak_k = 0;            ///< the largest surface temperature of the burst (its last shift's)
  std::optional<int> first_over; ///< the first shift (1-based) whose peak passes the limit
};
/// Throws std::invalid_argument for no shifts, a non-positive interval, a body without capacity
/// or conductance.
BurstTemperatures burst_temperatures(const LumpedBody& body, double oil_k, int shifts, double interval_s, double heat_j, double flash_k,
                                     double limit_k);

} // namespace syncopt::life
