// The engagement phase machine. Each mode is declared once (as Drake's witness
// functions): its law, the states it integrates, and its named witness functions with their
// directions and handlers. After a witness crosses zero the state is settled (clamped, impact
// applied), the mode switched and the integrator of the new mode's states restarted;
// statistics are accumulated across legs and integrators.

#include "syncopt/model/engagement.hpp"

#include "syncopt/parallel/cancellation.hpp"

#include <algorithm>
#include <initializer_list>
#include <limits>
#include <array>
#include <cmath>
#include <stdexcept>
#include <sstream>

#include "syncopt/model/dct_drag.hpp"
#include "syncopt/model/oil.hpp"
#include "syncopt/model/synchroniser_laws.hpp"

namespace syncopt::model {

namespace {

// State layout.
enum : int { P1, P2, X, V, DW, PSI, PHI, PHID, WFRIC, IMPULSE, WDRAG, kStates };
// A sleeve slower than the Coulomb loss's smooth-sign scale no longer feels the full loss: below
// it, with a force less than what holds it, it is at rest (M47).
constexpr double kRestSpeedMs = laws::kLossSpeedScaleMs;
constexpr double kUnused = 1.0;               // value of a witness that does not apply now
constexpr double kSpeedScaleMs = 1e-4;        // smooth sign of the sleeve speed (chamfer friction)
// Below this sleeve speed on a chamfer the smoothed friction no longer holds its full value, and
// a sleeve that the loads hold would creep on instead of stopping: the stick/slip decision is
// taken here, with the full friction (1 mm/s: 0.995 of it).
constexpr double kCreepSpeedMs = 10 * kSpeedScaleMs;
constexpr double kSlipScaleRadS = 1e-2;       // smooth sign of the slip (kinetic cone torque)
constexpr double kTorqueScaleNm = 1e-3;       // smooth |T_D| in the spline friction

// Modes: each phase, and the holds the smooth signs cannot represent.
enum class Mode { Hold0, Free1, Sync2, Hold3, Unblock3, Slip3, Travel4, Flight5, Contact5, Hold5, Tip5, Final6, Done };
constexpr int kModes = 13;

double sign_of(double x) { return x < 0 ? -1.0 : 1.0; }

// Wraps an angle into [-pitch/2, pitch/2).
double wrap(double angle, double pitch) { return angle - pitch * std::floor(angle / pitch + 0.5); }

// Everything one evaluation of the laws produces, for the trace and the peaks.
struct Evaluation {
  double sleeve_force_n = 0;
  double cone_torque_nm = 0;
  double chamfer_torque_nm = 0;
  double chamfer_force_n = 0;
  double drag_torque_nm = 0;
  double lock_margin_nm = 0;
};

} // namespace

// The mutable state of one engagement: copied to make a Prefix.
struct EngagementState {
  Mode mode = Mode::Hold0;
  bool resync = false;      // Sync2 entered again during ring unblocking (the cone slipped)
  bool in_groove = false;   // Hold0 entered from phase 1: a crossing sleeve at rest in the detent's groove (M47)
  bool ring_at_lug = false;
  bool at_gear_chamfers = false; // phase 4 ended at x_h: the alignment decides what follows
  double s = 1;             // sign of the slip at cone contact (of the initial slip before)
  double sync_sign = 1;     // sign of the slip the current Sync2 leg removes
  double flank = 1;         // d: direction the gear flank turns the gear
  double tip_sign = 1;      // sign of the gear's motion on the tip land
  double t = 0;
  std::array<double, kStates> y{};
  Phase phase = Phase::PressureBuildUp;
  double phase_start = 0;
  double next_sample = 0;
  std::size_t sample_index = 0; // into SimulationOptions::sample_times_s
  double sync_work_start = 0; // cone and drag work counters at cone contact
  double sync_drag_start = 0;
  long steps = 0;             // integrator steps taken, against solver.max_steps
  EngagementResult result;
};

struct EngagementSimulator::Prefix {
  EngagementState state;
};

struct EngagementSimulator::Impl final : OdeSystem {
  const Case& c;
  const ShiftDrag& drag;
  SimulationOptions options;
  EngagementState st;
  std::vector<std::pair<std::vector<int>, std::unique_ptr<Integrator>>> integrators;
  Integrator* active = nullptr; // the current mode's
  long restarts = 0;

  // Derived once per case.
  double area_m2, rho, eta, tan_b, r_i, lever_m, k_forward, lug_rad, pitch_rad;
  double x_0, x_c, x_unblocked, x_h, x_clr, x_end, mass_free1, inertia_unblock;
  double cone_area_mm2;
  double trace_interval_s; // solver.output_interval, widened to keep the trace within its cap over t_max
  double inertia_kgm2; // I_FW
  std::optional<double> initial_slip;

  // rtol times the size at which each state matters, so rtol alone sets the accuracy. The
  // chambers' pressures against the breakaway pressure (F_d0 + F_c) / A_S, the smallest at which
  // they decide an event (phase 0 ends there); against the supply, six times more in the default
  // case, the phase ends were 7.4 rtol out at rtol 1e-4. The sleeve speed against its
  // free-travel speed (about 0.1 m/s); the other scales are the resolution of the phase ends
  // (travel, slip, angles, work integrals).
  std::vector<double> absolute_tolerances(double rtol) const {
    const double held_n = c.detent.force_n + c.losses.coulomb_force_n; // zero only in an analytic reduction
    const double p = (held_n > 0 ? held_n : 1e-2 * c.actuator.hydraulic_force_limit_n()) / area_m2;
    const double scale[kStates] = {p, p, 1e-3, 1e-1, 1.0, 1e-2, 1e-3, 1e-1, 1.0, 1.0, 1.0};
    std::vector<double> atol(kStates);
    for (int i = 0; i < kStates; ++i) atol[i] = rtol * scale[i];
    return atol;
  }

  Impl(const Case& cs, const ShiftDrag& d, SimulationOptions o)
      : c(cs), drag(d), options(o) {
    const OilState oil = oil_state(c.oil, c.oil.temperature_k);
    area_m2 = c.actuator.piston_area_m2();
    rho = oil.density_kg_m3;
    eta = oil.dynamic_viscosity_pa_s;
    tan_b = std::tan(c.chamfer.angle_rad);
    r_i = c.chamfer.pitch_radius_m;
    lever_m = laws::cone_lever_m(c.cone);
    k_forward = laws::chamfer_factor(c.chamfer.angle_rad, c.chamfer.friction);
    lug_rad = c.chamfer.blocking_overlap_m / r_i;
    pitch_rad = 2.0 * kPi / c.chamfer.teeth;
    x_0 = c.sleeve.start_travel_m;
    if (!(x_0 == 0.0 || x_0 <= -c.detent.travel_m))
      throw std::invalid_argument("sleeve.start_travel_m = " + std::to_string(x_0) +
                                  " m: an engagement starts at neutral (0) or beyond the detent on the other side (<= -x_d)");
    x_c = c.sleeve.cone_contact_travel_m;
    x_unblocked = x_c + c.chamfer.blocking_overlap_m / tan_b;
    x_h = x_unblocked + c.sleeve.second_free_travel_m;
    x_clr = x_h + (c.chamfer.gear_overlap_m - c.chamfer.tip_land_half_width_m) / tan_b;
    x_end = x_clr + c.sleeve.final_travel_m; // (M21)
    mass_free1 = c.sleeve.mass_kg + c.ring.mass_kg;
    inertia_kgm2 = reflected_inertia_kgm2(c);
    inertia_unblock = inertia_kgm2 + c.ring.inertia_kgm2;
    initial_slip = initial_slip_rad_s(c, drag);
    cone_area_mm2 = 2.0 * kPi * c.cone.mean_radius_m * c.cone.face_width_m * 1e6;
    trace_interval_s = std::max(c.solver.output_interval_s, c.solver.max_time_s / kMaxTraceSamples);
  }

  // ---- laws ---------------------------------------------------------------------------------

  double sleeve_force(const double* y) const { return (y[P1] - y[P2]) * area_m2; } // (M9)

  // The two chambers, (M4) and (M5).
  void pressure_rates(double t, const double* y, double* ydot) const {
    if (options.hold_supply_force) {
      ydot[P1] = ydot[P2] = 0;
      return;
    }
    const Actuator& a = c.actuator;
    const double v = y[V];
    const double v1 = a.dead_volume_m3 + area_m2 * (y[X] - x_0); // (M47): V0 where the stroke starts
    const double v2 = a.dead_volume_m3 + area_m2 * (x_end - y[X]);
    const double q1 = laws::orifice_flow_m3_s(a.discharge_coefficient, a.apply_orifice_diameter_m,
                                              laws::solenoid_pressure_pa(a, t) - y[P1], rho) -
                      area_m2 * v - laws::leakage_flow_m3_s(a, y[P1], rho);
    const double q2 = laws::orifice_flow_m3_s(a.discharge_coefficient, a.vent_orifice_diameter_m, -y[P2], rho) +
                      area_m2 * v - laws::leakage_flow_m3_s(a, y[P2], rho);
    ydot[P1] = laws::effective_bulk_modulus_pa(a.bulk_modulus_pa, y[P1], q1) / v1 * q1;
    ydot[P2] = laws::effective_bulk_modulus_pa(a.bulk_modulus_pa, y[P2], q2) / v2 * q2;
  }

  double spline_force(double drag_nm) const {
    return c.ring.spline_friction * std::sqrt(drag_nm * drag_nm + kTorqueScaleNm * kTorqueScaleNm) / r_i;
  }

  // The cone pressed only by the spline friction F_SLD: a kinetic torque on the gear.
  double kinetic_cone_torque_nm(double f_sld, double slip) const {
    return -lever_m * c.cone.friction_dynamic * f_sld * laws::smooth_sign(slip, kSlipScaleRadS);
  }

  // ---- laws: one per mode family, each writing the rates of the states its modes integrate --

  // What every mode shares: the chambers, the drag, the impulse and drag-work counters.
  void evaluate(double t, const double* y, double* ydot, Evaluation& e) const {
    std::fill(ydot, ydot + kStates, 0.0);
    pressure_rates(t, y, ydot);
    e.sleeve_force_n = sleeve_force(y);
    e.drag_torque_nm = drag.torque_nm(y[DW]);
    ydot[IMPULSE] = e.sleeve_force_n;
    ydot[WDRAG] = e.drag_torque_nm * y[DW];
    (this->*spec().law)(y, ydot, e);
  }

  // Phase 0 and 1: the viscous cone drags the ring; in phase 1 the sleeve and ring travel.
  void free_travel_law(const double* y, double* ydot, Evaluation& e) const {
    const bool moving = spec().sleeve_free;
    const double x = y[X]; // held: where phase 0 or the detent's groove holds it
    const double h = laws::film_height_m(c.cone, c.sleeve, x);
    const double rel = y[DW] - y[PHID];
    const double t_visc = laws::viscous_cone_torque_nm(c.cone, eta, rel, h);
    e.cone_torque_nm = -t_visc;
    ydot[DW] = (-t_visc + e.drag_torque_nm) / inertia_kgm2;
    ydot[PHI] = y[PHID];
    ydot[PHID] = st.ring_at_lug ? 0.0 : t_visc / c.ring.inertia_kgm2;
    ydot[WFRIC] = t_visc * rel;
    if (moving) {
      const double v = y[V];
      ydot[X] = v;
      ydot[V] = (e.sleeve_force_n - laws::detent_force_n(c.detent, x) - laws::squeeze_film_force_n(c.cone, eta, v, h) -
                 laws::loss_force_n(c.losses, v)) / mass_free1;
    }
  }

  // Phase 2: the sleeve held at x_c, the cone's kinetic torque (M14) against the drag.
  void synchronisation_law(const double* y, double* ydot, Evaluation& e) const {
    const double t_c = lever_m * c.cone.friction_dynamic * std::max(e.sleeve_force_n, 0.0);
    e.cone_torque_nm = -st.sync_sign * t_c;
    ydot[DW] = (-st.sync_sign * t_c + e.drag_torque_nm) / inertia_kgm2;
    ydot[WFRIC] = t_c * st.sync_sign * y[DW];
  }

  // The sleeve held at the ring chamfer: the locked cone holds the drag.
  void held_at_ring_law(const double*, double*, Evaluation& e) const { e.cone_torque_nm = -e.drag_torque_nm; }

  // The sleeve held on a gear flank: the flank holds the gear against the drag while the
  // chambers go on filling.
  void held_on_flank_law(const double*, double*, Evaluation& e) const { e.chamfer_torque_nm = -e.drag_torque_nm; }

  // One degree of freedom along the chamfer (model.md 5.1 phase 3, 5.2 flank contact). In flank
  // contact the loads of free flight go on (model.md 5.2): the spline friction on the sleeve and
  // the kinetic cone torque on the gear.
  void chamfer_law(const double* y, double* ydot, Evaluation& e) const {
    const bool ring = spec().ring_turns;
    const double td = e.drag_torque_nm;
    const double dir = ring ? -st.s : st.flank;       // rotation the chamfer imposes
    const double moved = ring ? inertia_unblock : inertia_kgm2;
    const double v = y[V];
    const double f_sld = ring ? 0.0 : spline_force(td);
    const double t_cone = ring ? 0.0 : kinetic_cone_torque_nm(f_sld, y[DW]);
    const double t_theta = -dir * (td + t_cone);      // loads opposing that rotation, (M2) for the ring
    const double k = laws::chamfer_factor(c.chamfer.angle_rad, c.chamfer.friction * laws::smooth_sign(v, kSpeedScaleMs)); // (M16)
    // The chamfer couples rotation to travel, R_I d theta = tan(beta) dx (M17): one degree of freedom (M18).
    const double mass = c.sleeve.mass_kg + moved * tan_b / (k * r_i * r_i);
    const double accel = (e.sleeve_force_n - laws::loss_force_n(c.losses, v) - f_sld * laws::smooth_sign(v, kSpeedScaleMs) -
                          t_theta / (k * r_i)) / mass;
    const double theta_dd = tan_b * accel / r_i;
    ydot[X] = v;
    ydot[V] = accel;
    ydot[DW] = dir * theta_dd;
    ydot[PSI] = y[DW];
    e.chamfer_force_n = (moved * theta_dd + t_theta) / (k * r_i); // (M19)
    e.chamfer_torque_nm = dir * k * e.chamfer_force_n * r_i;
    if (ring) {
      const double demand = inertia_kgm2 * theta_dd + t_theta; // what the cone must give the gear
      e.cone_torque_nm = dir * demand;
      e.lock_margin_nm = lever_m * c.cone.friction_static * std::max(e.chamfer_force_n, 0.0) - std::abs(demand); // (M15)
    } else {
      e.cone_torque_nm = t_cone;
      ydot[WFRIC] = -t_cone * y[DW];
    }
  }

  // The cone slips under the ring (model.md 5.1 phase 3): the ring alone follows the chamfer,
  // and the kinetic cone torque k-limited by the chamfer force drags the gear.
  void slip_law(const double* y, double* ydot, Evaluation& e) const {
    const double dir = -st.s;
    const double v = y[V];
    const double k = laws::chamfer_factor(c.chamfer.angle_rad, c.chamfer.friction * laws::smooth_sign(v, kSpeedScaleMs));
    const double lever_kinetic = lever_m * c.cone.friction_dynamic;
    const double excess_m = k * r_i - lever_kinetic; // > 0 while the ring can slip
    const double accel = (e.sleeve_force_n - laws::loss_force_n(c.losses, v)) /
                         (c.sleeve.mass_kg + c.ring.inertia_kgm2 * tan_b / (r_i * std::max(excess_m, 1e-12)));
    const double force = e.sleeve_force_n - laws::loss_force_n(c.losses, v) - c.sleeve.mass_kg * accel;
    const double t_k = lever_kinetic * force;
    ydot[X] = v;
    ydot[V] = accel;
    ydot[DW] = (dir * t_k + e.drag_torque_nm) / inertia_kgm2;
    ydot[PSI] = y[DW];
    ydot[WFRIC] = t_k * (tan_b * v / r_i - dir * y[DW]);
    e.chamfer_force_n = force;
    e.chamfer_torque_nm = dir * k * force * r_i;
    e.cone_torque_nm = dir * t_k;
    e.lock_margin_nm = excess_m;
  }

  // Phase 4 and 5 off the flanks: the sleeve in flight (or stopped on the tip land), the gear
  // dragged by the spline-pressed cone.
  void flight_law(const double* y, double* ydot, Evaluation& e) const {
    const double f_sld = spline_force(e.drag_torque_nm);
    const double t_cone = kinetic_cone_torque_nm(f_sld, y[DW]);
    e.cone_torque_nm = t_cone;
    double t_tip = 0;
    if (!spec().sleeve_free) { // held on the tip land
      t_tip = -c.chamfer.friction * std::max(e.sleeve_force_n, 0.0) * r_i * st.tip_sign;
      e.chamfer_torque_nm = t_tip;
    } else {
      const double v = y[V];
      ydot[X] = v;
      ydot[V] = (e.sleeve_force_n - f_sld * laws::smooth_sign(v, kSpeedScaleMs) - laws::loss_force_n(c.losses, v)) /
                c.sleeve.mass_kg;
    }
    ydot[DW] = (e.drag_torque_nm + t_cone + t_tip) / inertia_kgm2;
    ydot[PSI] = y[DW];
    ydot[WFRIC] = -t_cone * y[DW];
  }

  // Phase 6: the sleeve alone to its end stop.
  void final_travel_law(const double* y, double* ydot, Evaluation&) const {
    ydot[X] = y[V];
    ydot[V] = (sleeve_force(y) - laws::loss_force_n(c.losses, y[V])) / c.sleeve.mass_kg;
  }

  // The laws' side results (forces, torques, margins) at a state, its rates discarded.
  Evaluation evaluated(double t, const double* y) const {
    double ydot[kStates];
    Evaluation e;
    evaluate(t, y, ydot, e);
    return e;
  }

  // ---- modes --------------------------------------------------------------------------------

  // A witness function (as in Drake): a named quantity whose zero, crossed in its direction, is
  // an event; its handler settles the state and picks the next mode. A witness that does not
  // apply at a state returns kUnused.
  struct Witness {
    const char* meaning = nullptr;
    int direction = 0; // +1 rising, -1 falling
    double (*value)(const Impl&, const double* y, const Evaluation& e) = nullptr;
    void (*on_cross)(Impl&) = nullptr;
  };

  // A list of at most N entries that a constant expression can hold (the mode table is one).
  template <class T, int N>
  struct FixedList {
    std::array<T, N> items{};
    int count = 0;
    constexpr FixedList() = default;
    constexpr FixedList(std::initializer_list<T> list) {
      for (const T& t : list) items[count++] = t; // more than N does not compile
    }
    constexpr const T* begin() const { return items.data(); }
    constexpr const T* end() const { return items.data() + count; }
    constexpr std::size_t size() const { return static_cast<std::size_t>(count); }
    constexpr bool empty() const { return count == 0; }
    constexpr const T& operator[](std::size_t i) const { return items[i]; }
  };

  struct ModeSpec {
    Mode mode;                  // the row's own mode: the table is in Mode's order (static_assert)
    Phase phase;
    void (Impl::*law)(const double* y, double* ydot, Evaluation& e) const;
    FixedList<int, kStates> states; // integrated; the laws give the others zero rates
    bool witnesses_read_laws;   // some witness needs the law's side results
    FixedList<Witness, 7> witnesses; // in priority order: the first that fired is handled
    bool sleeve_free = false;   // free travel and flight laws: the sleeve travels (not held at neutral or on a tip land)
    bool ring_turns = false;    // chamfer law: the chamfer turns ring and gear (unblocking), not the gear alone (a flank)
    bool may_start_at_end = false; // a zero travel: the first witness may start crossed, its event happens at once
  };

  static constexpr bool in_mode_order(const std::array<ModeSpec, kModes>& rows) {
    for (int i = 0; i < kModes; ++i)
      if (static_cast<int>(rows[i].mode) != i) return false;
    return true;
  }

  static const std::array<ModeSpec, kModes>& modes() {
    using I = Impl;
    using E = Evaluation;
    // The quadratures (cone work, impulse, drag work) ride along with every mode's states.
    static constexpr std::array<ModeSpec, kModes> table = {{
        {Mode::Hold0, Phase::PressureBuildUp, &I::free_travel_law, {P1, P2, DW, PHI, PHID, WFRIC, IMPULSE, WDRAG}, false,
         {{"force exceeds the detent and the losses", +1,
           [](const I& m, const double* y, const E&) { return m.sleeve_force(y) - m.breakaway_force_n(y[X]); },
           [](I& m) { m.enter(Mode::Free1); }},
          {"ring at its lug", +1, [](const I& m, const double* y, const E&) { return m.ring_to_lug_rad(y); },
           [](I& m) { m.on_ring_at_lug(); }}}},
        {Mode::Free1, Phase::FirstFreeTravel, &I::free_travel_law, {P1, P2, X, V, DW, PHI, PHID, WFRIC, IMPULSE, WDRAG}, false,
         {{"cone contact (x = x_c)", +1, [](const I& m, const double* y, const E&) { return y[X] - m.x_c; },
           [](I& m) { m.on_cone_contact(); }},
          {"ring at its lug", +1, [](const I& m, const double* y, const E&) { return m.ring_to_lug_rad(y); },
           [](I& m) { m.on_ring_at_lug(); }},
          {"past the detent (its force law's kink)", +1,
           [](const I& m, const double* y, const E&) {
             return y[X] < m.c.detent.travel_m ? y[X] - m.c.detent.travel_m : kUnused;
           },
           [](I& m) { m.enter(Mode::Free1); }},
          // (M47), a sleeve crossing from its other side: the groove's edge and neutral, where the
          // detent's force changes sign; and the sleeve stopped in the groove, held there.
          {"into the detent's groove (x = -x_d)", +1,
           [](const I& m, const double* y, const E&) { return y[X] < -m.c.detent.travel_m ? y[X] + m.c.detent.travel_m : kUnused; },
           [](I& m) { m.at_detent_kink(-m.c.detent.travel_m); }},
          {"through neutral (x = 0)", +1, [](const I&, const double* y, const E&) { return y[X] < 0.0 ? y[X] : kUnused; },
           [](I& m) { m.at_detent_kink(0.0); }},
          {"stopped in the detent's groove", -1,
           [](const I& m, const double* y, const E&) {
             return m.x_0 < 0.0 && std::abs(y[X]) < m.c.detent.travel_m ? y[V] - kRestSpeedMs : kUnused;
           },
           [](I& m) { m.on_stopped_in_groove(); }}}, /*sleeve_free*/ true, /*ring_turns*/ false, /*may_start_at_end*/ true},
        {Mode::Sync2, Phase::Synchronisation, &I::synchronisation_law, {P1, P2, DW, WFRIC, IMPULSE, WDRAG}, false,
         {{"slip removed", -1, [](const I& m, const double* y, const E&) { return m.st.sync_sign * y[DW]; },
           [](I& m) { m.on_synchronised(); }}}},
        {Mode::Hold3, Phase::RingUnblocking, &I::held_at_ring_law, {P1, P2, IMPULSE, WDRAG}, false,
         {{"force can push the ring chamfer", +1, [](const I& m, const double* y, const E&) { return m.hold3_release_n(y); },
           [](I& m) { m.enter_unblock3(); }}}},
        {Mode::Unblock3, Phase::RingUnblocking, &I::chamfer_law, {P1, P2, X, V, DW, PSI, IMPULSE, WDRAG}, true,
         {{"ring unblocked", +1, [](const I& m, const double* y, const E&) { return y[X] - m.x_unblocked; },
           [](I& m) { m.on_unblocked(); }},
          {"static cone torque exceeded", -1, [](const I&, const double*, const E& e) { return e.lock_margin_nm; },
           [](I& m) { m.on_cone_slip(); }},
          {"sleeve slowing to a creep", -1, [](const I&, const double* y, const E&) { return y[V] - kCreepSpeedMs; },
           [](I& m) { m.enter_hold3(); }},
          {"full friction would hold a slow sleeve", -1,
           [](const I& m, const double* y, const E&) { return m.hold3_release_n(y); },
           [](I& m) {
             if (m.st.y[V] >= kCreepSpeedMs) return m.enter(Mode::Unblock3); // fast: it slows down first
             m.enter_hold3();
           }}}, /*sleeve_free*/ false, /*ring_turns*/ true},
        {Mode::Slip3, Phase::RingUnblocking, &I::slip_law, {P1, P2, X, V, DW, PSI, WFRIC, IMPULSE, WDRAG}, false,
         {{"ring unblocked", +1, [](const I& m, const double* y, const E&) { return y[X] - m.x_unblocked; },
           [](I& m) { m.on_unblocked(); }},
          {"gear caught up with the ring", -1,
           [](const I& m, const double* y, const E&) { return m.tan_b * y[V] / m.r_i + m.st.s * y[DW]; },
           [](I& m) { m.on_cone_relocked(); }},
          {"kinetic cone torque holds the ring", -1, [](const I& m, const double* y, const E&) { return m.slip_excess_m(y); },
           [](I& m) { m.on_cone_relocked(); }}}},
        {Mode::Travel4, Phase::SecondFreeTravel, &I::flight_law, {P1, P2, X, V, DW, PSI, WFRIC, IMPULSE, WDRAG}, false,
         {{"sleeve at the gear chamfers (x = x_h)", +1, [](const I& m, const double* y, const E&) { return y[X] - m.x_h; },
           [](I& m) {
             m.st.y[X] = m.x_h;
             m.st.at_gear_chamfers = true; // run() hands over to the alignment
           }}}, /*sleeve_free*/ true, /*ring_turns*/ false, /*may_start_at_end*/ true},
        {Mode::Flight5, Phase::GearIndexing, &I::flight_law, {P1, P2, X, V, DW, PSI, WFRIC, IMPULSE, WDRAG}, false,
         {{"chamfer cleared (x = x_clr)", +1, [](const I& m, const double* y, const E&) { return y[X] - m.x_clr; },
           [](I& m) { m.on_flight_at_clear_travel(); }},
          {"gear flank reached", -1, [](const I& m, const double* y, const E&) { return m.flank_gap_m(y); },
           [](I& m) { m.on_flank_contact(); }}}, /*sleeve_free*/ true},
        {Mode::Contact5, Phase::GearIndexing, &I::chamfer_law, {P1, P2, X, V, DW, PSI, WFRIC, IMPULSE, WDRAG}, true,
         {{"chamfer cleared (x = x_clr)", +1, [](const I& m, const double* y, const E&) { return y[X] - m.x_clr; },
           [](I& m) { m.on_chamfer_cleared(); }},
          {"gear ran ahead of the flank", -1, [](const I&, const double*, const E& e) { return e.chamfer_force_n; },
           [](I& m) { m.enter(Mode::Flight5); }},
          {"sleeve pushed back to the tip land (x = x_h)", -1, [](const I& m, const double* y, const E&) { return y[X] - m.x_h; },
           [](I& m) { m.on_flank_to_tip_land(); }},
          {"forward motion fading", -1, [](const I&, const double* y, const E&) { return y[V] - kCreepSpeedMs; },
           [](I& m) { m.on_sleeve_slowing_on_flank(); }},
          {"backward motion fading", +1, [](const I&, const double* y, const E&) { return y[V] + kCreepSpeedMs; },
           [](I& m) { m.on_sleeve_slowing_on_flank(); }},
          {"full friction would hold the sleeve going on", -1,
           [](const I& m, const double* y, const E& e) { return m.flank_balance(y, e.drag_torque_nm).drive_on_n; },
           [](I& m) { m.on_flank_balance_crossed(); }},
          {"full friction would hold the sleeve pushed back", -1,
           [](const I& m, const double* y, const E& e) { return m.flank_balance(y, e.drag_torque_nm).push_back_n; },
           [](I& m) { m.on_flank_balance_crossed(); }}}},
        {Mode::Hold5, Phase::GearIndexing, &I::held_on_flank_law, {P1, P2, IMPULSE, WDRAG}, false,
         {{"full friction lets the sleeve drive on", +1,
           [](const I& m, const double* y, const E&) { return m.flank_balance(y, m.drag.torque_nm(y[DW])).drive_on_n; },
           [](I& m) { m.enter(Mode::Contact5); }},
          {"full friction lets the loads push the sleeve back", +1,
           [](const I& m, const double* y, const E&) { return m.flank_balance(y, m.drag.torque_nm(y[DW])).push_back_n; },
           [](I& m) { m.enter(Mode::Contact5); }}}},
        {Mode::Tip5, Phase::GearIndexing, &I::flight_law, {P1, P2, DW, PSI, WFRIC, IMPULSE, WDRAG}, false,
         {{"gear stopped on the tip land", -1, [](const I& m, const double* y, const E&) { return m.st.tip_sign * y[DW]; },
           [](I& m) {
             m.st.y[DW] = 0;
             m.enter_tip(0.0);
           }},
          {"slid off the tip land", +1,
           [](const I& m, const double* y, const E&) { return std::abs(m.offset_m(y)) - m.c.chamfer.tip_land_half_width_m; },
           [](I& m) { m.enter(Mode::Flight5); }}}},
        {Mode::Final6, Phase::FinalTravel, &I::final_travel_law, {P1, P2, X, V, IMPULSE}, false,
         {{"sleeve at its end stop (x = x_end)", +1, [](const I& m, const double* y, const E&) { return y[X] - m.x_end; },
           [](I& m) { m.on_end_stop(); }}}, /*sleeve_free*/ false, /*ring_turns*/ false, /*may_start_at_end*/ true},
        {Mode::Done, Phase::FinalTravel, &I::final_travel_law, {}, false, {}},
    }};
    static_assert(in_mode_order(table), "the mode table's rows are in Mode's order");
    return table;
  }

  const std::array<ModeSpec, kModes>& mode_table = modes(); // bound once: no guard check per call
  const ModeSpec& spec() const { return mode_table[static_cast<int>(st.mode)]; }

  Phase phase_of(Mode m) const {
    if (m == Mode::Sync2 && st.resync) return Phase::RingUnblocking;
    if (m == Mode::Hold0 && st.in_groove) return Phase::FirstFreeTravel; // (M47): held on the way, not at the start
    return mode_table[static_cast<int>(m)].phase;
  }

  // The full state from the active integrator's states and the held ones.
  void unpack(const double* packed, double* y) const {
    std::copy(st.y.begin(), st.y.end(), y);
    const auto& states = spec().states;
    for (std::size_t i = 0; i < states.size(); ++i) y[states[i]] = packed[i];
  }

  int rhs(double t, const double* packed, double* packed_dot) override {
    double y[kStates], ydot[kStates];
    unpack(packed, y);
    Evaluation e;
    evaluate(t, y, ydot, e);
    const auto& states = spec().states;
    for (std::size_t i = 0; i < states.size(); ++i) {
      packed_dot[i] = ydot[states[i]];
      if (!std::isfinite(packed_dot[i])) return 1; // recoverable: CVODE retries with a smaller step
    }
#ifndef NDEBUG
    for (int i = 0; i < kStates; ++i) // a held state must be one the law holds
      if (ydot[i] != 0.0 && std::find(states.begin(), states.end(), i) == states.end()) return -1;
#endif
    return 0;
  }

  int roots(double t, const double* packed, double* g) override {
    double y[kStates];
    unpack(packed, y);
    const ModeSpec& m = spec();
    Evaluation e;
    if (m.witnesses_read_laws) {
      double ydot[kStates];
      evaluate(t, y, ydot, e);
    }
    for (std::size_t i = 0; i < m.witnesses.size(); ++i) g[i] = m.witnesses[i].value(*this, y, e);
    return 0;
  }

  // Handles the first witness that fired, in the mode's priority order.
  void on_root(const std::vector<int>& fired) {
    const ModeSpec& m = spec();
    for (std::size_t i = 0; i < m.witnesses.size(); ++i)
      if (fired[i]) return m.witnesses[i].on_cross(*this);
  }

  // ---- witness quantities -------------------------------------------------------------------

  // Circumferential offset of the sleeve tooth from the gear tooth, within one pitch.
  double offset_m(const double* y) const { return r_i * wrap(y[PSI], pitch_rad); } // (M20)

  // What holds a sleeve at rest at x: the detent (none at the other side's engaged position) and
  // the Coulomb loss.
  double breakaway_force_n(double x_m) const { return laws::detent_force_n(c.detent, x_m) + c.losses.coulomb_force_n; }

  double ring_to_lug_rad(const double* y) const { return st.ring_at_lug ? kUnused : st.s * y[PHI] - lug_rad; }

  // k R_I - n_c mu_C R_C / sin(alpha): the ring slips while positive.
  double slip_excess_m(const double* y) const {
    const double k = laws::chamfer_factor(c.chamfer.angle_rad, c.chamfer.friction * laws::smooth_sign(y[V], kSpeedScaleMs));
    return k * r_i - lever_m * c.cone.friction_dynamic;
  }

  // Axial distance from the sleeve tooth to the gear flank it is heading for (free flight).
  double flank_gap_m(const double* y) const {
    const double e = std::abs(offset_m(y));
    return x_h + (std::min(e, c.chamfer.gear_overlap_m) - c.chamfer.tip_land_half_width_m) / tan_b - y[X];
  }

  // ---- integrators: one per set of integrated states, made when a mode first needs it -------

  Integrator& integrator_for(const FixedList<int, kStates>& states) {
    for (auto& [set, integrator] : integrators)
      if (std::equal(set.begin(), set.end(), states.begin(), states.end())) return *integrator;
    const std::vector<double> all = absolute_tolerances(c.solver.relative_tolerance);
    std::vector<double> atol;
    for (int i : states) atol.push_back(all[i]);
    integrators.emplace_back(std::vector<int>(states.begin(), states.end()), std::make_unique<Integrator>(static_cast<int>(states.size()), c.solver.method,
                                                                   c.solver.relative_tolerance, atol, c.solver.max_step_s));
    return *integrators.back().second;
  }

  // Restarts the current mode's integrator at st.t from st.y.
  void restart_integrator() {
    const ModeSpec& m = spec();
    if (m.states.empty()) return;
    active = &integrator_for(m.states);
    double packed[kStates];
    for (std::size_t i = 0; i < m.states.size(); ++i) packed[i] = st.y[m.states[i]];
    std::vector<int> directions;
    for (const Witness& w : m.witnesses) directions.push_back(w.direction);
    active->restart(*this, st.t, packed, directions);
    ++restarts;
  }

  // The full state at t within the active integrator's last step.
  void interpolate(double t, double* y) const {
    double packed[kStates];
    active->interpolate(t, packed);
    unpack(packed, y);
  }

  IntegratorStats integrator_stats() const {
    IntegratorStats total;
    for (const auto& entry : integrators) total += entry.second->stats();
    total.reinitialisations = restarts;
    return total;
  }

  void reset_integrator_stats() {
    for (auto& entry : integrators) entry.second->reset_stats();
    restarts = 0;
  }

  // ---- bookkeeping --------------------------------------------------------------------------

  EngagementResult& r() { return st.result; }

  // The peaks at a state; a trace row too when recording (only then are the laws evaluated).
  void observe(double t, const double* y, bool record) {
    const double f_h = sleeve_force(y);
    EngagementResult& res = r();
    res.peak_p1_pa = std::max(res.peak_p1_pa, y[P1]);
    res.peak_sleeve_force_n = std::max(res.peak_sleeve_force_n, f_h);
    if (st.phase == Phase::Synchronisation) {
      res.sync_force_peak_n = std::max(res.sync_force_peak_n, f_h);
      res.max_cone_pressure_n_mm2 = std::max(res.max_cone_pressure_n_mm2, f_h / (cone_area_mm2 * std::sin(c.cone.angle_rad)));
    }
    if (st.phase == Phase::GearIndexing) res.second_bump_force_n = std::max(res.second_bump_force_n, f_h);
    if (!record) return;
    const Evaluation e = evaluated(t, y);
    res.trace.push_back({t, y[X], y[V], y[P1], y[P2], y[DW], drag.output_speed_rad_s() + y[DW], e.cone_torque_nm,
                         e.chamfer_torque_nm, e.drag_torque_nm, f_h, st.phase});
  }

  // Samples the trace on its grid up to the integrator's current time.
  void sample_until(double t_now) {
    if (!options.record_trace) return;
    double y[kStates];
    while (st.next_sample < t_now && static_cast<double>(r().trace.size()) < kMaxTraceSamples) {
      interpolate(st.next_sample, y);
      observe(st.next_sample, y, true);
      st.next_sample = following_sample();
    }
  }

  double following_sample() {
    if (options.sample_times_s.empty()) return st.next_sample + trace_interval_s;
    ++st.sample_index;
    return st.sample_index < options.sample_times_s.size() ? options.sample_times_s[st.sample_index]
                                                            : std::numeric_limits<double>::infinity();
  }

  // The given sample times after the run's end: the end state, held.
  void hold_end_state(EngagementResult& res) const {
    if (!options.record_trace || options.sample_times_s.empty()) return;
    TraceSample held{0, st.y[X], st.y[V], st.y[P1], st.y[P2], st.y[DW], drag.output_speed_rad_s() + st.y[DW], 0, 0, 0,
                     sleeve_force(st.y.data()), st.phase};
    if (!res.trace.empty()) {
      held.cone_torque_nm = res.trace.back().cone_torque_nm;
      held.chamfer_torque_nm = res.trace.back().chamfer_torque_nm;
      held.drag_torque_nm = res.trace.back().drag_torque_nm;
    }
    for (std::size_t i = res.trace.size(); i < options.sample_times_s.size(); ++i) {
      held.t_s = options.sample_times_s[i];
      res.trace.push_back(held);
    }
  }

  // Closes the current phase's record at st.t and opens p's.
  void begin_phase(Phase p) {
    if (p == st.phase) return;
    r().phases.push_back({st.phase, st.phase_start, st.t});
    st.phase = p;
    st.phase_start = st.t;
  }

  void enter(Mode m) {
    st.mode = m;
    begin_phase(phase_of(m));
    ++r().events;
    restart_integrator();
  }

  void impact(const std::string& what, double loss_j) { r().impacts.push_back({what, st.t, loss_j}); }

  void fail(Outcome o, const std::string& cause, double have = kNotGiven, double need = kNotGiven) {
    EngagementResult& res = r();
    res.outcome = o;
    if (given(have) && given(need) && need > 0) res.failure_margin = std::min((have - need) / need, 0.0);
    res.final_phase = st.phase;
    res.end_time_s = st.t;
    res.cause = cause;
    res.phases.push_back({st.phase, st.phase_start, st.t});
    st.mode = Mode::Done;
  }

  // A failure between the capacity of a torque path and the drag opposing it, both kept for figures.
  void fail_torques(Outcome o, const std::string& cause, double capacity_nm, double drag_nm) {
    r().failure_capacity_nm = capacity_nm;
    r().failure_drag_nm = drag_nm;
    fail(o, cause, capacity_nm, drag_nm);
  }

  // ---- events -------------------------------------------------------------------------------

  // The largest T_D,opp (M1) on the way from `from_slip` to synchronism.
  double largest_opposing_drag(double from_slip) const {
    double largest = -1e300;
    constexpr int kSamples = 64;
    for (int i = 0; i <= kSamples; ++i) {
      const double slip = from_slip * (1.0 - static_cast<double>(i) / kSamples);
      largest = std::max(largest, st.s * drag.torque_nm(slip));
    }
    return largest;
  }

  void on_cone_contact() {
    double* y = st.y.data();
    impact("cone contact", 0.5 * mass_free1 * y[V] * y[V]);
    r().ring_angle_at_contact_rad = y[PHI];
    y[X] = x_c;
    y[V] = 0;
    st.s = sign_of(y[DW]);
    y[PHI] = st.s * lug_rad;
    y[PHID] = 0;
    r().contact_slip_rad_s = y[DW];
    begin_phase(Phase::Synchronisation); // failures found at contact belong to phase 2
    const double pi_c = laws::pi_cone(c.cone);
    const double pi_i = laws::pi_index(c.chamfer, c.cone);
    std::ostringstream why;
    if (pi_i > pi_c) {
      why << "blocking torque exceeds cone torque at contact: Pi_I = " << pi_i << " > Pi_C = " << pi_c;
      return fail(Outcome::EarlyUnblocking, why.str(), pi_c, pi_i);
    }
    const double t_c_max = lever_m * c.cone.friction_dynamic * c.actuator.hydraulic_force_limit_n();
    const double opposing = largest_opposing_drag(y[DW]);
    if (opposing >= t_c_max) {
      why << "largest opposing drag " << opposing << " N m over the slip range reaches the cone capacity T_C,max = "
          << t_c_max << " N m";
      return fail_torques(Outcome::NoSynchronisation, why.str(), t_c_max, opposing);
    }
    st.sync_sign = st.s;
    st.sync_work_start = y[WFRIC];
    st.sync_drag_start = y[WDRAG];
    enter(Mode::Sync2);
  }

  void on_synchronised() {
    double* y = st.y.data();
    y[DW] = 0; // clamp: the root lands a hair past zero
    if (!st.resync) {
      r().sync_time_s = st.t - st.phase_start;
      r().sync_friction_work_j = y[WFRIC] - st.sync_work_start;
      r().sync_drag_work_j = y[WDRAG] - st.sync_drag_start;
      begin_phase(Phase::RingUnblocking); // a block-out belongs to phase 3
      const double t_theta = st.s * drag.torque_nm(0.0);
      const double capacity = k_forward * r_i * (c.actuator.hydraulic_force_limit_n() - c.losses.coulomb_force_n);
      if (t_theta >= capacity) {
        std::ostringstream why;
        why << "drag opposing unblocking T_D,theta = " << t_theta << " N m reaches k R_I (P_IN A_S - F_c) = " << capacity
            << " N m";
        return fail_torques(Outcome::BlockOut, why.str(), capacity, t_theta);
      }
    }
    st.resync = true; // any further synchronisation happens inside ring unblocking
    enter_hold3();
  }

  // The hold before unblocking lasts until the force can push the chamfer against the drag
  // and the losses; zero length when it already can.
  void enter_hold3() {
    st.y[V] = 0;
    if (hold3_release_n(st.y.data()) > 0) return enter_unblock3();
    enter(Mode::Hold3);
  }

  // Unblocking starts with the cone locked only if the static cone torque holds the gear at
  // once: the lock-margin root sees only a crossing, and at the sleeve's breakaway the chamfer
  // factor is the frictionless 1 / tan(beta), above the forward one (model.md 5.1, issue 9).
  void enter_unblock3() {
    st.mode = Mode::Unblock3;
    if (evaluated(st.t, st.y.data()).lock_margin_nm < 0) {
      const double k = laws::chamfer_factor(c.chamfer.angle_rad, c.chamfer.friction * laws::smooth_sign(st.y[V], kSpeedScaleMs));
      if (k * r_i > lever_m * c.cone.friction_dynamic) {
        impact("cone slipped at the start of unblocking (static cone torque below the chamfer's)", 0.0);
        return enter(Mode::Slip3);
      }
    }
    enter(Mode::Unblock3);
  }

  // The gear caught up with the ring, or the kinetic cone torque holds the ring again: ring and
  // gear lock inelastically; the generalised momentum along the chamfer is conserved.
  void on_cone_relocked() {
    double* y = st.y.data();
    const double dir = -st.s;
    const double ring_rate = tan_b * y[V] / r_i;
    const double gear_rate = dir * y[DW];
    const double lever = tan_b / r_i;
    const double momentum = c.sleeve.mass_kg * y[V] + (c.ring.inertia_kgm2 * ring_rate + inertia_kgm2 * gear_rate) * lever;
    const double mass = c.sleeve.mass_kg + inertia_unblock * lever * lever;
    const double ke_before = 0.5 * c.sleeve.mass_kg * y[V] * y[V] + 0.5 * c.ring.inertia_kgm2 * ring_rate * ring_rate +
                             0.5 * inertia_kgm2 * gear_rate * gear_rate;
    y[V] = momentum / mass;
    y[DW] = dir * lever * y[V];
    impact("cone locked again during unblocking", ke_before - 0.5 * mass * y[V] * y[V]);
    enter(Mode::Unblock3);
  }

  // F_H - T_D,theta / (k R_I) - F_c: positive once the sleeve can push the chamfer.
  double hold3_release_n(const double* y) const {
    return sleeve_force(y) - st.s * drag.torque_nm(y[DW]) / (k_forward * r_i) - c.losses.coulomb_force_n;
  }

  void on_unblocked() {
    double* y = st.y.data();
    y[X] = x_unblocked;
    y[PHI] = 0;
    y[PHID] = 0;
    y[PSI] = 0;
    enter(Mode::Travel4);
  }

  void on_cone_slip() {
    // The gear's inertia demand broke the static lock: the ring re-blocks and the cone
    // synchronises the gear again before unblocking resumes (decision, docs/decisions.md).
    double* y = st.y.data();
    impact("cone slip during unblocking (sleeve re-blocked)", 0.5 * c.sleeve.mass_kg * y[V] * y[V]);
    y[V] = 0;
    st.sync_sign = sign_of(y[DW]);
    enter(Mode::Sync2);
  }

  // Start of phase 5: the alignment decides the case (model.md 5.2).
  void start_indexing(std::optional<double> alignment_rad) {
    double* y = st.y.data();
    const double travelled = y[PSI];
    const double psi0 = alignment_rad.value_or(pitch_rad / 2.0 - travelled);
    st.at_gear_chamfers = false;
    r().alignment_rad = psi0;
    y[PSI] = psi0 + travelled;
    y[X] = x_h;
    r().indexing_slip_rad_s = y[DW];
    const double e = offset_m(y);
    const double td = drag.torque_nm(y[DW]);
    if (std::abs(e) <= c.chamfer.tip_land_half_width_m) {
      r().indexing_case = IndexingCase::TipOnTip;
      impact("tooth tip on tip", 0.5 * c.sleeve.mass_kg * y[V] * y[V]);
      y[V] = 0;
      return enter_tip(y[DW] != 0 ? sign_of(y[DW]) : sign_of(td));
    }
    if (std::abs(e) >= c.chamfer.gear_overlap_m) r().indexing_case = IndexingCase::IdealGap;
    else r().indexing_case = sign_of(e) * td > 0 ? IndexingCase::PositiveFlank : IndexingCase::NegativeFlank;
    enter(Mode::Flight5);
  }

  void enter_tip(double motion_sign) {
    const double* y = st.y.data();
    if (y[DW] == 0) {
      const double td = drag.torque_nm(0.0);
      const double hold = c.chamfer.friction * std::max(sleeve_force(y), 0.0) * r_i;
      if (std::abs(td) <= hold) {
        std::ostringstream why;
        why << "gear at rest on the tip land: |T_D| = " << std::abs(td) << " N m <= mu_I F_H R_I = " << hold << " N m";
        return fail(Outcome::TipStall, why.str(), std::abs(td), hold);
      }
      motion_sign = sign_of(td);
    }
    st.tip_sign = motion_sign;
    enter(Mode::Tip5);
  }

  void on_flank_contact() { // the inelastic flank impact (M22)
    double* y = st.y.data();
    st.flank = sign_of(offset_m(y));
    const double inertia = inertia_kgm2;
    const double closing = y[V] - st.flank * r_i * y[DW] / tan_b;
    const double j = closing / (1.0 / c.sleeve.mass_kg + r_i * r_i / (inertia * tan_b * tan_b));
    const double ke_before = 0.5 * c.sleeve.mass_kg * y[V] * y[V] + 0.5 * inertia * y[DW] * y[DW];
    y[V] -= j / c.sleeve.mass_kg;
    y[DW] += st.flank * j * r_i / (inertia * tan_b);
    const double ke_after = 0.5 * c.sleeve.mass_kg * y[V] * y[V] + 0.5 * inertia * y[DW] * y[DW];
    impact("gear flank contact", ke_before - ke_after);
    st.mode = Mode::Contact5;
    if (std::abs(y[V]) < kCreepSpeedMs) return on_sleeve_slowing_on_flank(); // the creep roots cannot see it
    enter(Mode::Contact5);
  }

  // The flank law ends where its flank does (model.md 5.2): the sleeve stops on the tip land
  // and the gear, keeping its slip, slides over the land or stalls there.
  void on_flank_to_tip_land() {
    double* y = st.y.data();
    impact("sleeve pushed back up the gear flank onto the tip land", 0.5 * c.sleeve.mass_kg * y[V] * y[V]);
    y[X] = x_h;
    y[V] = 0;
    enter_tip(y[DW] != 0 ? sign_of(y[DW]) : 0.0);
  }

  // The sleeve slows to a creep on a flank: with the full friction, either the loads drive it on
  // (forward against the forward chamfer factor, or back up the flank against the backward one)
  // or they hold it there, where the smoothed friction would let it creep for ever.
  struct FlankBalance {
    double drive_on_n;  // net force down the flank with the full forward friction
    double push_back_n; // net force up the flank with the full backward friction
    double t_theta_nm;
  };
  // The spline-pressed cone resists the gear's motion with its full kinetic torque either way (the
  // smoothed sign gives none at rest, where a held sleeve would then be driven on at once).
  FlankBalance flank_balance(const double* y, double td) const {
    const double f_sld = spline_force(td);
    const double cone_nm = lever_m * c.cone.friction_dynamic * f_sld;
    const double t_drive = -st.flank * td + cone_nm; // opposing the rotation the flank imposes going on
    const double t_back = -st.flank * td - cone_nm;  // turning the gear back while the sleeve is pushed up
    const double resisting_n = c.losses.coulomb_force_n + f_sld;
    const double k_backward = laws::chamfer_factor(c.chamfer.angle_rad, -c.chamfer.friction);
    return {sleeve_force(y) - resisting_n - t_drive / (k_forward * r_i),
            t_back / (k_backward * r_i) - sleeve_force(y) - resisting_n, t_drive};
  }

  // A sleeve the loads hold on the flank stops there (the flank couples the gear's slip to the
  // sleeve's travel, so the gear stops with it) and waits for the chambers: the hold releases
  // when the full-friction balance turns. The drag at rest is constant in the hold and F_H rises
  // monotonically to its settled value, so the hold is a block-out at once when even the settled
  // force cannot drive the sleeve on (t_max ends it otherwise, as a guard).
  void on_sleeve_slowing_on_flank() {
    double* y = st.y.data();
    const FlankBalance b = flank_balance(y, drag.torque_nm(y[DW]));
    if (b.drive_on_n > 0 || b.push_back_n > 0) return enter(Mode::Contact5);
    y[V] = 0;
    y[DW] = 0;
    const double td = drag.torque_nm(0.0);
    const FlankBalance held = flank_balance(y, td);
    if (held.drive_on_n > 0 || held.push_back_n > 0) return enter(Mode::Contact5); // at rest the kinetic cone torque is gone
    const double needed_n = sleeve_force(y) - held.drive_on_n;
    // F_H of a held sleeve once the chambers settle, the most a hold can reach: found here, where
    // a sleeve stops on a flank, not for every engagement.
    const double settled_force_n = laws::settled_apply_pressure_pa(c.actuator, rho) * area_m2;
    if (settled_force_n <= needed_n) {
      std::ostringstream why;
      why << "sleeve stopped on the gear chamfer: drag " << td << " N m against the indexing torque (T_D,theta = "
          << held.t_theta_nm << " N m); driving on needs F_H > " << needed_n << " N, more than the settled "
          << settled_force_n << " N (P_IN A_S less the leakage; F_H = " << sleeve_force(y) << " N at the stop)";
      return fail(Outcome::BlockOut, why.str(), settled_force_n, needed_n);
    }
    impact("sleeve held on the gear flank until the chambers drive it on", 0.0);
    enter(Mode::Hold5);
  }

  // Either balance crossed: a fast sleeve slows down first; a slow one is decided now.
  void on_flank_balance_crossed() {
    if (std::abs(st.y[V]) >= kCreepSpeedMs) return enter(Mode::Contact5);
    on_sleeve_slowing_on_flank();
  }

  // In free flight the sleeve reached x_clr: cleared if the tooth passes beside the gear tooth;
  // inside it, the flank witness crossed in the same step and the flank is met first.
  void on_flight_at_clear_travel() {
    if (std::abs(offset_m(st.y.data())) >= c.chamfer.gear_overlap_m - 1e-12 || flank_gap_m(st.y.data()) > 0)
      return on_chamfer_cleared();
    on_flank_contact();
  }

  void on_chamfer_cleared() {
    double* y = st.y.data();
    impact("chamfer cleared, dog teeth stop the slip", 0.5 * inertia_kgm2 * y[DW] * y[DW]);
    y[X] = x_clr;
    y[DW] = 0;
    enter(Mode::Final6);
  }

  void on_end_stop() {
    st.y[X] = x_end;
    EngagementResult& res = r();
    res.phases.push_back({st.phase, st.phase_start, st.t});
    res.outcome = Outcome::Engaged;
    res.final_phase = st.phase;
    res.end_time_s = st.t;
    res.total_time_s = st.t;
    st.mode = Mode::Done;
  }

  // (M47): the detent's force changes its law at x; the travel is put there exactly, so the
  // witness that fired reads as passed.
  void at_detent_kink(double x_m) {
    st.y[X] = x_m;
    enter(Mode::Free1);
  }

  // (M47): a crossing sleeve that came to rest in the groove stays there until the force exceeds
  // the detent and the losses at that travel.
  void on_stopped_in_groove() {
    st.y[V] = 0;
    if (sleeve_force(st.y.data()) > breakaway_force_n(st.y[X])) return enter(Mode::Free1);
    st.in_groove = true;
    enter(Mode::Hold0);
  }

  void on_ring_at_lug() {
    st.ring_at_lug = true;
    st.y[PHI] = st.s * lug_rad;
    st.y[PHID] = 0;
    enter(st.mode);
  }

  // A leg whose end is where it starts (a zero travel) is empty: its end event, the row's first
  // witness, happens at once instead of a root that CVODE cannot see at the initial point.
  bool leg_is_empty() {
    const ModeSpec& m = spec();
    if (!m.may_start_at_end) return false;
    if (m.witnesses[0].value(*this, st.y.data(), Evaluation{}) < 0) return false;
    m.witnesses[0].on_cross(*this);
    return true;
  }

  bool over_budget() {
    if (st.steps <= c.solver.max_steps && r().events <= kMaxEvents) return false; // every step: no stream
    std::ostringstream why;
    if (st.steps > c.solver.max_steps)
      why << "step budget solver.max_steps = " << c.solver.max_steps << " exhausted in " << name_of(st.phase)
          << " at t = " << st.t * 1e3 << " ms";
    else if (r().events > kMaxEvents)
      why << "event budget of " << kMaxEvents << " mode changes exhausted in " << name_of(st.phase) << " at t = "
          << st.t * 1e3 << " ms";
    else
      return false;
    fail(Outcome::SolverFailure, why.str());
    return true;
  }

  // Integrates until the outcome is decided or the sleeve reaches the gear chamfers (x = x_h).
  void run() {
    while (st.mode != Mode::Done) {
      if (over_budget()) return;
      if ((st.steps & 31) == 0) parallel::Abandonment::throw_if_requested(); // a relaxed load each 32 steps
      if (st.at_gear_chamfers) return;
      if (leg_is_empty()) continue;
      ++st.steps;
      const auto status = active->step(c.solver.max_time_s);
      sample_until(active->t());
      st.t = active->t();
      unpack(active->y(), st.y.data());
      observe(st.t, st.y.data(), false);
      if (status == Integrator::Status::Failure) return fail(Outcome::SolverFailure, active->last_error());
      if (status == Integrator::Status::Root) {
        on_root(active->root_slots());
        continue;
      }
      if (status == Integrator::Status::StopTime || st.t >= c.solver.max_time_s) {
        std::ostringstream why;
        if (st.mode == Mode::Hold3) { // the force settled below what unblocking needs: a block-out, not a slow run
          const double needed_n = sleeve_force(st.y.data()) - hold3_release_n(st.y.data());
          why << "sleeve held at the ring chamfer until t_max = " << c.solver.max_time_s << " s: F_H = "
              << sleeve_force(st.y.data()) << " N (the supply less the leakage) never exceeded T_D,theta / (k R_I) + F_c = "
              << needed_n << " N";
          return fail(Outcome::BlockOut, why.str(), sleeve_force(st.y.data()), needed_n);
        }
        if (st.mode == Mode::Hold5) { // likewise on a gear flank
          const double needed_n = sleeve_force(st.y.data()) - flank_balance(st.y.data(), drag.torque_nm(0.0)).drive_on_n;
          why << "sleeve stopped on the gear chamfer until t_max = " << c.solver.max_time_s << " s: F_H = "
              << sleeve_force(st.y.data()) << " N (the supply less the leakage) never exceeded the " << needed_n
              << " N that drives it on against the drag";
          return fail(Outcome::BlockOut, why.str(), sleeve_force(st.y.data()), needed_n);
        }
        why << "t_max = " << c.solver.max_time_s << " s passed in " << name_of(st.phase);
        return fail(Outcome::Timeout, why.str());
      }
    }
  }

  void begin() {
    st = EngagementState{};
    if (!options.sample_times_s.empty()) st.next_sample = options.sample_times_s.front();
    EngagementResult& res = r();
    if (!initial_slip || !std::isfinite(*initial_slip)) {
      res.initial_slip_rad_s = kNotGiven;
      return fail(Outcome::NoIdleEquilibrium, drag.no_equilibrium_reason());
    }
    const double slip0 = *initial_slip;
    res.initial_slip_rad_s = slip0;
    res.sleeve_travel_m = x_end;
    st.s = sign_of(slip0);
    st.y[DW] = slip0;
    st.y[X] = x_0;
    if (options.hold_supply_force) st.y[P1] = c.actuator.supply_pressure_pa;
    if (c.actuator.hydraulic_force_limit_n() <= c.detent.force_n + c.losses.coulomb_force_n) {
      std::ostringstream why;
      why << "P_IN A_S = " << c.actuator.hydraulic_force_limit_n() << " N <= F_d0 + F_c = "
          << c.detent.force_n + c.losses.coulomb_force_n << " N";
      return fail(Outcome::NoBreakaway, why.str(), c.actuator.hydraulic_force_limit_n(), c.detent.force_n + c.losses.coulomb_force_n);
    }
    st.mode = Mode::Hold0;
    restart_integrator();
    restarts = 0; // the start is not a re-initialisation
    // Zero-length phase 0 when the force already exceeds the detent at t = 0.
    if (sleeve_force(st.y.data()) > breakaway_force_n(x_0)) enter(Mode::Free1);
  }

  EngagementResult complete(const IntegratorStats& earlier) {
    EngagementResult res = st.result;
    res.solver = earlier;
    res.solver += integrator_stats();
    hold_end_state(res);
    if (options.record_trace && options.sample_times_s.empty()) {
      res.trace_interval_s = trace_interval_s;
      res.trace_interval_widened = trace_interval_s > c.solver.output_interval_s;
    }
    res.friction_work_j = st.y[WFRIC];
    res.shift_impulse_ns = st.y[IMPULSE];
    const double area_total = c.cone.count * cone_area_mm2;
    res.specific_friction_work_j_mm2 = res.friction_work_j / area_total;
    if (res.sync_time_s && *res.sync_time_s > 0)
      res.mean_specific_friction_power_w_mm2 = res.sync_friction_work_j / area_total / *res.sync_time_s;
    if (res.sync_force_peak_n > 0 && res.second_bump_force_n > 0)
      res.second_bump_ratio = res.second_bump_force_n / res.sync_force_peak_n;
    return res;
  }
};

EngagementSimulator::EngagementSimulator(const Case& c, const ShiftDrag& drag, SimulationOptions options)
    : impl_(std::make_unique<Impl>(c, drag, options)) {}

EngagementSimulator::~EngagementSimulator() = default;

std::shared_ptr<const EngagementSimulator::Prefix> EngagementSimulator::run_to_indexing() {
  Impl& m = *impl_;
  m.reset_integrator_stats();
  m.begin();
  m.run();
  auto prefix = std::make_shared<Prefix>();
  prefix->state = m.st;
  prefix->state.result.solver = m.integrator_stats();
  return prefix;
}

EngagementResult EngagementSimulator::finish(const Prefix& prefix, std::optional<double> alignment_rad) {
  Impl& m = *impl_;
  m.st = prefix.state;
  if (m.st.mode == Mode::Done) return m.complete(prefix.state.result.solver);
  m.reset_integrator_stats();
  if (!alignment_rad) alignment_rad = m.c.operating.alignment_rad;
  if (alignment_rad && !std::isfinite(*alignment_rad)) // "not given" is std::nullopt, never NaN
    throw std::invalid_argument("the tooth alignment psi_0 must be a finite angle");
  m.start_indexing(alignment_rad);
  m.run();
  return m.complete(prefix.state.result.solver); // the prefix's solver work plus this continuation's
}

double EngagementSimulator::alignment_for_offset(const Prefix& prefix, double offset_m) const {
  return offset_m / impl_->c.chamfer.pitch_radius_m - prefix.state.y[PSI];
}

EngagementResult EngagementSimulator::simulate(std::optional<double> alignment_rad) {
  const auto prefix = run_to_indexing();
  return finish(*prefix, alignment_rad);
}

} // namespace syncopt::model
