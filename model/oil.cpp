#include "model/oil.hpp"

#include <cmath>

namespace syncopt::model {
namespace {
constexpr double kWaltherOffsetCst = 0.7; // ASTM D341, valid for nu >= 2 cSt
double loglog(double nu_m2_s) { return std::log10(std::log10(nu_m2_s * 1e6 + kWaltherOffsetCst)); }
} // namespace

WaltherFit walther_fit(double nu1_m2_s, double t1_k, double nu2_m2_s, double t2_k) {
  WaltherFit fit;
  fit.b = (loglog(nu1_m2_s) - loglog(nu2_m2_s)) / (std::log10(t2_k) - std::log10(t1_k));
  fit.a = loglog(nu1_m2_s) + fit.b * std::log10(t1_k);
  return fit;
}

double walther_kinematic_viscosity_m2_s(const WaltherFit& fit, double temperature_k) {
  const double nu_cst = std::pow(10.0, std::pow(10.0, fit.a - fit.b * std::log10(temperature_k))) - kWaltherOffsetCst;
  return nu_cst * 1e-6;
}

OilState oil_state(const Oil& oil, double temperature_k) {
  const WaltherFit fit = walther_fit(oil.kinematic_viscosity_40c_m2_s, 40.0 + kCelsiusToKelvin,
                                     oil.kinematic_viscosity_100c_m2_s, 100.0 + kCelsiusToKelvin);
  OilState s;
  s.temperature_k = temperature_k;
  s.density_kg_m3 = oil.density_15c_kg_m3 *
                    (1.0 - oil.density_coefficient_per_k * (temperature_k - (15.0 + kCelsiusToKelvin)));
  s.kinematic_viscosity_m2_s = walther_kinematic_viscosity_m2_s(fit, temperature_k);
  s.dynamic_viscosity_pa_s = s.density_kg_m3 * s.kinematic_viscosity_m2_s;
  return s;
}

} // namespace syncopt::model
