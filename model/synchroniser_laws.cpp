#include "syncopt/model/synchroniser_laws.hpp"

#include <algorithm>

namespace syncopt::model::laws {
namespace {
constexpr double kPressureTransitionPa = 1e3;  // dP_t of the regularised square root
constexpr double kCavitationPressurePa = -1e5; // P_cav, gauge
constexpr double kCavitationScalePa = 1e4;     // softening width above the floor
} // namespace

// model.md (M6)
double orifice_flow_m3_s(double discharge_coefficient, double diameter_m, double dp_pa, double density_kg_m3) {
  const double area = kPi * diameter_m * diameter_m / 4.0;
  return discharge_coefficient * area * std::sqrt(2.0 / density_kg_m3) * signed_sqrt(dp_pa, kPressureTransitionPa);
}

// model.md (M7)
double leakage_flow_m3_s(const Actuator& a, double dp_pa, double density_kg_m3) {
  const double area = kPi * a.piston_diameter_m * a.leakage_gap_m;
  return a.discharge_coefficient * area * std::sqrt(2.0 / density_kg_m3) * signed_sqrt(dp_pa, kPressureTransitionPa);
}

// model.md (M8)
double effective_bulk_modulus_pa(double bulk_modulus_pa, double pressure_pa, double net_inflow_m3_s) {
  if (net_inflow_m3_s >= 0) return bulk_modulus_pa;
  const double above_floor = std::max(pressure_pa - kCavitationPressurePa, 0.0);
  return bulk_modulus_pa * (1.0 - std::exp(-above_floor / kCavitationScalePa));
}

// model.md (M3)
double settled_apply_pressure_pa(const Actuator& a, double density_kg_m3) {
  // The net inflow falls monotonically with P1 from P_IN's orifice flow at 0 to minus the
  // leakage at P_IN: bisection to the last bit.
  double low = 0, high = a.supply_pressure_pa;
  for (int i = 0; i < 200 && high - low > 0; ++i) {
    const double mid = 0.5 * (low + high);
    if (mid <= low || mid >= high) break;
    const double net = orifice_flow_m3_s(a.discharge_coefficient, a.apply_orifice_diameter_m, a.supply_pressure_pa - mid, density_kg_m3) -
                       leakage_flow_m3_s(a, mid, density_kg_m3);
    (net > 0 ? low : high) = mid;
  }
  return low;
}

double solenoid_pressure_pa(const Actuator& a, double t_s) {
  if (a.solenoid_delay_s <= 0) return a.supply_pressure_pa;
  return a.supply_pressure_pa * (1.0 - std::exp(-t_s / a.solenoid_delay_s));
}

// model.md (M10)
double detent_force_n(const Detent& d, double x_m) {
  if (x_m >= d.travel_m || x_m <= -d.travel_m) return 0.0;
  if (x_m >= 0.0) return d.force_n * (1.0 - x_m / d.travel_m);
  return -d.force_n * (1.0 + x_m / d.travel_m); // (M47): coming from the other side, the groove pulls the sleeve in
}

// model.md (M11)
double loss_force_n(const Losses& l, double v_m_s) {
  return l.coulomb_force_n * smooth_sign(v_m_s, kLossSpeedScaleMs) + l.viscous_coefficient_ns_m * v_m_s;
}

double film_height_m(const Cone& c, const Sleeve& s, double x_m) {
  return c.residual_film_m + std::max(s.cone_contact_travel_m - x_m, 0.0) * std::sin(c.angle_rad);
}

// model.md (M12)
double squeeze_film_force_n(const Cone& c, double eta_pa_s, double v_m_s, double h_m) {
  const double b = c.land_semi_width_m;
  const double sin_a = std::sin(c.angle_rad);
  return c.land_count * 16.0 * kPi * eta_pa_s * c.mean_radius_m * b * b * b * v_m_s * sin_a * sin_a / (h_m * h_m * h_m);
}

// model.md (M13)
double viscous_cone_torque_nm(const Cone& c, double eta_pa_s, double relative_speed_rad_s, double h_m) {
  const double r = c.mean_radius_m;
  return c.count * c.land_count * 4.0 * kPi * eta_pa_s * r * r * r * c.land_semi_width_m * relative_speed_rad_s / h_m;
}

} // namespace syncopt::model::laws
