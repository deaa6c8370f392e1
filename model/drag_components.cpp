#include "syncopt/model/drag_components.hpp"

#include <algorithm>
#include <cmath>

#include "syncopt/model/oil.hpp"

namespace syncopt::model::drag {
namespace {
constexpr double kSignSpeedRadS = 0.5;
constexpr double kGravity = 9.81;

double smooth_max(double a, double b, double width) { return 0.5 * (a + b + std::sqrt((a - b) * (a - b) + width * width)); }
} // namespace

double smooth_sign(double speed_rad_s) { return std::tanh(speed_rad_s / kSignSpeedRadS); }

// drag.md (D10), (D11)
double bearing_torque_nm(double f0, double pitch_diameter_m, double nu_m2_s, double speed_rad_s) {
  // Catalogue form 1e-7 f0 (nu n)^(2/3) dm^3 [N mm] with nu in cSt, n in rpm, dm in mm.
  const double nu_n = nu_m2_s * 1e6 * std::abs(speed_rad_s) * 60.0 / (2.0 * kPi);
  const double speed_term = smooth_max(std::cbrt(nu_n * nu_n), 160.0, 2.0);
  const double dm_mm = pitch_diameter_m * 1e3;
  return 1e-7 * f0 * speed_term * dm_mm * dm_mm * dm_mm * 1e-3;
}

// drag.md (D12), (D13)
double couette_torque_nm(double r1, double r2, double length_m, double mu_pa_s, double nu_m2_s, double dw) {
  const double w = std::abs(dw);
  const double laminar = 4.0 * kPi * mu_pa_s * length_m * w * r1 * r1 * r2 * r2 / (r2 * r2 - r1 * r1);
  const double re = w * r1 * (r2 - r1) / nu_m2_s;
  double e = 1.0;
  if (re >= 1e4) e = 0.0065 * std::pow(re, 0.8);
  else if (re >= 500) e = 0.103 * std::sqrt(re);
  else if (re >= 64) e = 0.2 * std::pow(re, 0.4);
  return laminar * std::max(1.0, e);
}

// drag.md (D14)-(D16)
double clutch_pack_torque_isothermal_nm(const ClutchPack& p, double mu, double rho, double w1, double w2,
                                        double capillary_pressure_pa) {
  const double ri = p.inner_radius_m, ro = p.outer_radius_m, h = p.clearance_m;
  const double slip = std::abs(w2 - w1);
  const double shear = kPi * mu * slip / (2.0 * h); // per interface, times (r_b^4 - r_a^4)
  const double c = rho * (3 * w1 * w1 + 4 * w1 * w2 + 3 * w2 * w2) / 10.0;
  const double q = p.open_flow_m3_s / p.interfaces;
  const double ri2 = ri * ri, ro2 = ro * ro;
  double re2 = ro2; // wetted outer radius squared
  if (c > 0) {
    const double q_full = kPi * h * h * h * c * (ro2 - ri2) / (12.0 * mu * std::log(ro / ri));
    if (p.film_model == FilmModel::Yuan) {
      if (q < q_full) {
        // Root of p(r) - p_b = 0 on the rising branch (drag.md 5.2; p(r) integrates (D15)), p_b the meniscus pressure.
        const double k = 6.0 * mu * q / (kPi * h * h * h);
        auto f = [&](double r) { return 0.5 * c * (r * r - ri2) - k * std::log(r / ri) - capillary_pressure_pa; };
        const double lo0 = std::max(ri, std::sqrt(k / c));
        if (lo0 >= ro || f(lo0) >= 0) re2 = ri2;          // the film has collapsed
        else if (f(ro) <= 0) re2 = ro2;                    // capillarity keeps it full
        else {
          double lo = lo0, hi = ro;
          for (int i = 0; i < 60; ++i) {
            const double mid = 0.5 * (lo + hi);
            (f(mid) < 0 ? lo : hi) = mid;
          }
          const double r = 0.5 * (lo + hi);
          re2 = r * r;
        }
      }
    } else {
      const double phi = std::min(1.0, q / q_full);
      re2 = ri2 + phi * (ro2 - ri2);
    }
  }
  const double liquid = p.groove_factor * shear * (re2 * re2 - ri2 * ri2);
  const double mist = p.mist_ratio * shear * (ro2 * ro2 - re2 * re2);
  return p.interfaces * (liquid + mist);
}

// drag.md (D17), (D18)
ClutchDrag clutch_pack_torque_nm(const ClutchPack& p, const Oil& oil, double sump_k, double w1, double w2) {
  const double capillary = -2.0 * oil.surface_tension_n_m * oil.contact_angle_cos / p.clearance_m;
  auto torque_at = [&](double t_k) {
    const OilState s = oil_state(oil, t_k);
    return clutch_pack_torque_isothermal_nm(p, s.dynamic_viscosity_pa_s, s.density_kg_m3, w1, w2, capillary);
  };
  const double slip = std::abs(w2 - w1);
  if (!p.film_heating || slip == 0) return {torque_at(sump_k), sump_k};
  // T_f = T_sump + T(T_f) |dw| / G, G = N_int 4 k pi (ro^2 - ri^2) / h (drag.md 5.5), by the
  // Illinois variant of regula falsi on [T_sump, T_sump + 200 K].
  const double g = p.interfaces * 4.0 * oil.conductivity_w_mk * kPi *
                   (p.outer_radius_m * p.outer_radius_m - p.inner_radius_m * p.inner_radius_m) / p.clearance_m;
  auto residual = [&](double t_k, double* torque) {
    *torque = torque_at(t_k);
    return t_k - sump_k - *torque * slip / g;
  };
  double ta = sump_k, tb = sump_k + 200.0, torque_a = 0, torque_b = 0;
  double fa = residual(ta, &torque_a), fb = residual(tb, &torque_b);
  if (fa >= 0) return {torque_a, ta};
  if (fb <= 0) return {torque_b, tb};
  int side = 0;
  double t = ta, torque = torque_a;
  for (int i = 0; i < 60 && tb - ta > 1e-4; ++i) {
    t = (ta * fb - tb * fa) / (fb - fa);
    const double ft = residual(t, &torque);
    if ((ft < 0) == (fa < 0)) {
      ta = t, fa = ft;
      if (side == -1) fb *= 0.5;
      side = -1;
    } else {
      tb = t, fb = ft;
      if (side == +1) fa *= 0.5;
      side = +1;
    }
    if (std::abs(ft) < 1e-6) break;
  }
  return {torque, t};
}

// drag.md (D19)
double churning_torque_nm(double rp, double b, double h, double v0, double rho, double nu, double speed_rad_s) {
  const double w = std::abs(speed_rad_s);
  if (w == 0 || h <= 0) return 0.0;
  const double dp = 2.0 * rp;
  const double re = w * rp * rp / nu;
  const double fr = w * w * rp / kGravity;
  const double re_c = w * rp * b / nu;
  // The power laws as one exponential of logarithms each, and only the regime in use: the
  // drag map spends a quarter of its time here.
  const double ln_h = std::log(h / dp), ln_v = std::log(v0 / (dp * dp * dp)), ln_fr = std::log(fr);
  const auto laminar = [&] { return 1.366 * std::exp(0.45 * ln_h + 0.1 * ln_v - 0.6 * ln_fr - 0.21 * std::log(re)); };
  const auto turbulent = [&] { return 3.644 * std::exp(0.1 * ln_h - 0.35 * ln_v - 0.88 * ln_fr + 0.85 * std::log(b / dp)); };
  double cm = 0;
  if (re_c > 9000) cm = turbulent();
  else if (re_c > 6000) cm = laminar() + (turbulent() - laminar()) * (re_c - 6000) / 3000; // linear blend [A]
  else cm = laminar();
  const double theta = std::acos(1.0 - std::min(h / rp, 2.0));
  const double wetted = rp * rp * (2 * theta - std::sin(2 * theta)) + 2 * rp * b * theta;
  return 0.5 * rho * w * w * wetted * rp * rp * rp * cm;
}

// drag.md (D20)
double windage_torque_nm(double radius_m, double multiplier, double rho_g, double nu_g, double speed_rad_s) {
  const double w = std::abs(speed_rad_s);
  if (w == 0) return 0.0;
  const double re = w * radius_m * radius_m / nu_g;
  const double cm = re < 3e5 ? 3.87 / std::sqrt(re) : 0.146 * std::pow(re, -0.2);
  const double r2 = radius_m * radius_m;
  return multiplier * 0.5 * rho_g * w * w * r2 * r2 * radius_m * cm;
}

} // namespace syncopt::model::drag
