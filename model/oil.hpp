#pragma once
// Oil properties against temperature (drag.md section 2): Walther / ASTM D341 kinematic
// viscosity through two points (c = 0.7), density linear in temperature, mu = rho nu.

#include "syncopt/model/parameters.hpp"

namespace syncopt::model {

inline constexpr double kCelsiusToKelvin = 273.15;

/// Walther line log10(log10(nu_cSt + 0.7)) = a - b log10(T_K), fitted through two points.
struct WaltherFit {
  double a = 0;
  double b = 0;
};

WaltherFit walther_fit(double nu1_m2_s, double t1_k, double nu2_m2_s, double t2_k);
double walther_kinematic_viscosity_m2_s(const WaltherFit& fit, double temperature_k);

/// Oil state at one temperature; evaluate once per engagement, not in a right-hand side.
struct OilState {
  double temperature_k = 0;
  double density_kg_m3 = 0;
  double kinematic_viscosity_m2_s = 0;
  double dynamic_viscosity_pa_s = 0;
};

/// Vogel law nu = a exp(b / (T - c)) through three points (used when the case gives a cold point).
struct VogelFit {
  double ln_a = 0;
  double b = 0;
  double c_k = 0;
};
VogelFit vogel_fit(const double temperatures_k[3], const double nu_m2_s[3]);
double vogel_kinematic_viscosity_m2_s(const VogelFit& fit, double temperature_k);

/// The oil's state at a temperature: Walther through (40, 100 degC), or Vogel through those and
/// the case's cold point.
OilState oil_state(const Oil& oil, double temperature_k);

} // namespace syncopt::model
