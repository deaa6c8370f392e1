#pragma once
// One synchroniser engagement, from the solenoid command to the sleeve at its end stop
// (model.md sections 1-5): a hybrid system of seven phases integrated by CVODE, each phase
// a mode with its own laws and root functions. Failures are outcomes, never exceptions.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "syncopt/model/integrator.hpp"
#include "syncopt/model/drag_torque.hpp"
#include "syncopt/model/parameters.hpp"

namespace syncopt::model {

enum class Phase {
  PressureBuildUp,
  FirstFreeTravel,
  Synchronisation,
  RingUnblocking,
  SecondFreeTravel,
  GearIndexing,
  FinalTravel,
};
inline constexpr int kPhaseCount = 7;
constexpr std::array<std::string_view, kPhaseCount> enum_names(Phase) {
  return {"pressure_build_up", "first_free_travel", "synchronisation", "ring_unblocking", "second_free_travel", "gear_indexing", "final_travel"};
}

enum class Outcome {
  Engaged,
  NoBreakaway,       ///< P_IN A_S <= F_d0 + F_c
  NoSynchronisation, ///< the largest opposing drag over [dw_c, 0] reaches T_C,max
  EarlyUnblocking,   ///< T_B > T_C at cone contact (Pi_I > Pi_C)
  BlockOut,          ///< the chamfer cannot turn the gear against the drag (ring or gear chamfer)
  TipStall,          ///< tooth tip on tip with the gear held by the tip-land friction
  Timeout,           ///< t_max passed
  NoIdleEquilibrium, ///< the free input shaft has no idle speed: a property of the transmission at this point
  SolverFailure,     ///< the integrator gave up or a budget ran out; the message says why
};
constexpr std::array<std::string_view, 9> enum_names(Outcome) {
  return {"engaged",  "no_breakaway", "no_synchronisation", "early_unblocking", "block_out",
          "tip_stall", "timeout",      "no_idle_equilibrium", "solver_failure"};
}

enum class IndexingCase { NotReached, IdealGap, PositiveFlank, NegativeFlank, TipOnTip };
constexpr std::array<std::string_view, 5> enum_names(IndexingCase) {
  return {"not_reached", "ideal_gap", "positive_flank", "negative_flank", "tip_on_tip"};
}

struct PhaseRecord {
  Phase phase;
  double start_s;
  double end_s;
};

struct ImpactRecord {
  std::string what;
  double time_s;
  double energy_loss_j;
};

/// One row of the engagement trace.
struct TraceSample {
  double t_s, x_m, v_m_s, p1_pa, p2_pa, slip_rad_s;
  double gear_speed_rad_s;  ///< w_o + dw (NaN when the drag model does not know w_o)
  double cone_torque_nm;    ///< on the gear from the cone (viscous, kinetic or locked)
  double chamfer_torque_nm; ///< on ring + gear (unblocking) or gear (indexing) from the chamfers
  double drag_torque_nm;
  double sleeve_force_n;    ///< F_H = (P1 - P2) A_S
  Phase phase;
};

/// Quantities a run may not reach are std::optional: absent, not NaN.
struct EngagementResult {
  Outcome outcome = Outcome::Timeout;
  Phase final_phase = Phase::PressureBuildUp; ///< the phase the run ended in
  double end_time_s = 0;                      ///< time of the outcome
  std::string cause;                          ///< for a failure: the quantities that caused it
  /// For a failure decided by an inequality (have >= need): (have - need) / need, negative; a
  /// continuous measure of how far the design is from not failing this way. Not given for a
  /// timeout, a solver failure or a missing idle equilibrium.
  std::optional<double> failure_margin;
  /// For a failure between two torques on the gear (no synchronisation, block-out at unblocking):
  /// the capacity it failed against and the opposing drag it cites, N m, both positive.
  std::optional<double> failure_capacity_nm, failure_drag_nm;
  std::vector<PhaseRecord> phases;            ///< in order; boundaries are event times
  IndexingCase indexing_case = IndexingCase::NotReached;
  std::optional<double> alignment_rad;  ///< psi_0 used at the start of phase 4

  std::optional<double> total_time_s;  ///< sleeve at x_end (engaged only)
  std::optional<double> sync_time_s;   ///< length of phase 2
  double initial_slip_rad_s = 0;
  std::optional<double> contact_slip_rad_s;      ///< dw_c
  std::optional<double> ring_angle_at_contact_rad;  ///< the angle the viscous torque had turned the ring to
  std::optional<double> indexing_slip_rad_s;     ///< dw at x_h

  double peak_p1_pa = 0;
  double peak_sleeve_force_n = 0;
  double sync_force_peak_n = 0;        ///< largest F_H in phase 2
  double second_bump_force_n = 0;      ///< largest F_H in gear indexing
  std::optional<double> second_bump_ratio; ///< second / sync peak
  double friction_work_j = 0;          ///< cone friction work, all phases
  double sync_friction_work_j = 0;     ///< of which in phase 2
  double sync_drag_work_j = 0;         ///< drag work on the gear in phase 2
  double specific_friction_work_j_mm2 = 0;        ///< W / (n_c A), A = 2 pi R_C w_cone
  double mean_specific_friction_power_w_mm2 = 0;  ///< q / t_sync
  double max_cone_pressure_n_mm2 = 0;             ///< F_N / (A sin alpha), largest in phase 2
  double shift_impulse_ns = 0;                    ///< integral of F_H dt
  double sleeve_travel_m = 0;
  std::vector<ImpactRecord> impacts;

  IntegratorStats solver;
  long events = 0;
  std::vector<TraceSample> trace; ///< only with SimulationOptions::record_trace
  /// The trace's sampling interval: solver.output_interval, widened where that would give more
  /// than kMaxTraceSamples over t_max (a long engagement is simulated whole, its trace coarser).
  /// Absent without a trace or with given sample times.
  std::optional<double> trace_interval_s;
  bool trace_interval_widened = false;
};

struct SimulationOptions {
  bool record_trace = false;
  /// With record_trace: the trace at exactly these times (ascending, >= 0) instead of every
  /// solver.output_interval; those after the run's end hold the end state (the engagement is
  /// over), so the trace has one row per time. Calibration compares it with a measured trace.
  std::vector<double> sample_times_s;
  /// Analytic reductions (model.md section 7): the chambers held at P1 = P_IN, P2 = 0 from t = 0.
  bool hold_supply_force = false;
};

/// The simulator: reads an immutable case and drag, owns its integrator workspace.
/// Not thread-safe; use one per thread (the Case and ShiftDrag may be shared).
class EngagementSimulator {
 public:
  EngagementSimulator(const Case& c, const ShiftDrag& drag, SimulationOptions options = {});
  ~EngagementSimulator();

  /// The whole engagement. `alignment_rad` is psi_0 at the start of phase 4; not given: the
  /// case's, else the one that puts the sleeve tooth mid-gap at x_h (ideal gap).
  EngagementResult simulate(std::optional<double> alignment_rad = std::nullopt);

  /// Phases 0-4 do not depend on the tooth alignment: run them once...
  struct Prefix;
  std::shared_ptr<const Prefix> run_to_indexing();
  /// ...and finish from there for any alignment.
  EngagementResult finish(const Prefix& prefix, std::optional<double> alignment_rad = std::nullopt);
  /// The alignment psi_0 that puts the nearest gear tooth `offset_m` from the sleeve tooth at x_h
  /// (e of (M20): 0 is tip on tip, half a pitch the ideal gap), after this prefix.
  double alignment_for_offset(const Prefix& prefix, double offset_m) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace syncopt::model
