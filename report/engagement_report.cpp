#include "report/engagement_report.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <unistd.h>

namespace syncopt::report {
namespace {

nlohmann::json number_or_null(double v) { return model::given(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

} // namespace

nlohmann::json engagement_to_json(const model::EngagementResult& r) {
  nlohmann::json phases = nlohmann::json::array();
  for (const auto& p : r.phases)
    phases.push_back({{"name", model::phase_name(p.phase)}, {"start_s", p.start_s}, {"end_s", p.end_s}});
  nlohmann::json impacts = nlohmann::json::array();
  for (const auto& i : r.impacts) impacts.push_back({{"what", i.what}, {"time_s", i.time_s}, {"energy_loss_j", i.energy_loss_j}});
  nlohmann::json j = {
      {"outcome", model::outcome_name(r.outcome)},
      {"phase", model::phase_name(r.final_phase)},
      {"end_time_s", r.end_time_s},
      {"cause", r.cause},
      {"failure_margin", number_or_null(r.failure_margin)},
      {"total_time_s", number_or_null(r.total_time_s)},
      {"sync_time_s", number_or_null(r.sync_time_s)},
      {"phases", phases},
      {"indexing_case", model::indexing_case_name(r.indexing_case)},
      {"alignment_rad", number_or_null(r.alignment_rad)},
      {"initial_slip_rad_s", r.initial_slip_rad_s},
      {"contact_slip_rad_s", number_or_null(r.contact_slip_rad_s)},
      {"indexing_slip_rad_s", number_or_null(r.indexing_slip_rad_s)},
      {"ring_angle_at_contact_rad", number_or_null(r.ring_angle_at_contact_rad)},
      {"peak_pressure_pa", r.peak_p1_pa},
      {"peak_sleeve_force_n", r.peak_sleeve_force_n},
      {"sync_force_peak_n", r.sync_force_peak_n},
      {"second_bump_force_n", r.second_bump_force_n},
      {"second_bump_ratio", number_or_null(r.second_bump_ratio)},
      {"friction_work_j", r.friction_work_j},
      {"sync_friction_work_j", r.sync_friction_work_j},
      {"specific_friction_work_j_mm2", r.specific_friction_work_j_mm2},
      {"mean_specific_friction_power_w_mm2", r.mean_specific_friction_power_w_mm2},
      {"max_cone_pressure_n_mm2", r.max_cone_pressure_n_mm2},
      {"shift_impulse_ns", r.shift_impulse_ns},
      {"sleeve_travel_m", r.sleeve_travel_m},
      {"impacts", impacts},
      {"solver",
       {{"steps", r.solver.steps},
        {"rhs_evaluations", r.solver.rhs_evaluations},
        {"jacobian_evaluations", r.solver.jacobian_evaluations},
        {"root_evaluations", r.solver.root_evaluations},
        {"error_test_failures", r.solver.error_test_failures},
        {"nonlinear_failures", r.solver.nonlinear_failures},
        {"events", r.events}}},
  };
  return j;
}

std::string engagement_to_text(const model::EngagementResult& r) {
  std::ostringstream os;
  os << std::fixed;
  os << "outcome: " << model::outcome_name(r.outcome);
  if (r.outcome == model::Outcome::Engaged) os << " in " << std::setprecision(2) << r.total_time_s * 1e3 << " ms";
  else os << " in " << model::phase_name(r.final_phase) << " at " << std::setprecision(2) << r.end_time_s * 1e3 << " ms: " << r.cause;
  os << "\n\nphase                  start [ms]   end [ms]   length [ms]\n";
  for (const auto& p : r.phases)
    os << "  " << std::left << std::setw(20) << model::phase_name(p.phase) << std::right << std::setw(10) << p.start_s * 1e3
       << std::setw(11) << p.end_s * 1e3 << std::setw(12) << (p.end_s - p.start_s) * 1e3 << "\n";
  auto line = [&](const char* what, double v, const char* unit, int precision) {
    os << "  " << std::left << std::setw(36) << what << std::right << std::setw(12) << std::setprecision(precision);
    if (model::given(v)) os << v;
    else os << "-";
    os << " " << unit << "\n";
  };
  os << "\n";
  line("synchronisation time", r.sync_time_s * 1e3, "ms", 2);
  line("initial slip", r.initial_slip_rad_s, "rad/s", 2);
  line("slip at cone contact", r.contact_slip_rad_s, "rad/s", 2);
  line("slip at gear chamfers", r.indexing_slip_rad_s, "rad/s", 2);
  os << "  " << std::left << std::setw(36) << "indexing case" << std::right << std::setw(12)
     << model::indexing_case_name(r.indexing_case) << "\n";
  line("tooth alignment psi_0", r.alignment_rad, "rad", 4);
  line("peak chamber pressure P1", r.peak_p1_pa * 1e-6, "MPa", 3);
  line("peak sleeve force", r.peak_sleeve_force_n, "N", 1);
  line("force peak, synchronisation", r.sync_force_peak_n, "N", 1);
  line("force peak, second bump", r.second_bump_force_n, "N", 1);
  line("second bump ratio", r.second_bump_ratio, "", 3);
  line("cone friction work", r.friction_work_j, "J", 2);
  line("specific friction work", r.specific_friction_work_j_mm2, "J/mm^2", 4);
  line("mean specific friction power", r.mean_specific_friction_power_w_mm2, "W/mm^2", 3);
  line("max cone pressure", r.max_cone_pressure_n_mm2, "N/mm^2", 3);
  line("shift impulse", r.shift_impulse_ns, "N s", 3);
  line("sleeve travel", r.sleeve_travel_m * 1e3, "mm", 3);
  os << "  solver: " << r.solver.steps << " steps, " << r.solver.rhs_evaluations << " rhs, " << r.solver.jacobian_evaluations
     << " jacobians, " << r.solver.root_evaluations << " root evaluations, " << r.events << " events\n";
  return os.str();
}

std::string trace_to_csv(const model::EngagementResult& r) {
  std::ostringstream os;
  os << std::setprecision(9);
  os << "time_s,sleeve_position_m,sleeve_speed_m_s,p1_pa,p2_pa,slip_rad_s,gear_speed_rad_s,cone_torque_nm,chamfer_torque_nm,"
        "drag_torque_nm,sleeve_force_n,phase\n";
  for (const auto& s : r.trace)
    os << s.t_s << "," << s.x_m << "," << s.v_m_s << "," << s.p1_pa << "," << s.p2_pa << "," << s.slip_rad_s << ","
       << s.gear_speed_rad_s << ","
       << s.cone_torque_nm << "," << s.chamfer_torque_nm << "," << s.drag_torque_nm << "," << s.sleeve_force_n << ","
       << model::phase_name(s.phase) << "\n";
  return os.str();
}

std::vector<Figure> engagement_figures(const model::EngagementResult& r, const std::string& csv) {
  std::ostringstream marks;
  int n = 0;
  for (const auto& p : r.phases) {
    marks << "set arrow " << ++n << " from " << p.end_s * 1e3 << ", graph 0 to " << p.end_s * 1e3
          << ", graph 1 nohead dt 2 lc rgb '#888888'\n";
    marks << "set label " << n << " '" << model::phase_name(p.phase) << "' at " << 0.5 * (p.start_s + p.end_s) * 1e3
          << ", graph " << (n % 2 ? 0.95 : 0.88) << " center font ',8'\n";
  }
  std::string script;
  for (const std::string& term : {std::string("svg size 900,500 dynamic"), std::string("pngcairo size 900,500")}) {
    const std::string ext = term.rfind("svg", 0) == 0 ? "svg" : "png";
    script += "set terminal " + term + " noenhanced\nset datafile separator ','\nset key off\nset grid\n" + marks.str();
    script += "set output 'sleeve_displacement." + ext +
              "'\nset title 'Sleeve displacement'\nset xlabel 'time [ms]'\nset ylabel 'sleeve position [mm]'\n"
              "plot 'trace.csv' using ($1*1e3):($2*1e3) every ::1 with lines lw 2 lc rgb '#1f77b4'\n";
    script += "set output 'chamber_pressures." + ext +
              "'\nset title 'Chamber pressures'\nset key on bottom right\nset ylabel 'pressure [MPa]'\n"
              "plot 'trace.csv' using ($1*1e3):($4*1e-6) every ::1 with lines lw 2 title 'P1 (apply)', "
              "'' using ($1*1e3):($5*1e-6) every ::1 with lines lw 2 title 'P2 (vented)'\nunset key\n";
  }
  return run_gnuplot(script, "trace.csv", csv,
                     {"sleeve_displacement.svg", "chamber_pressures.svg", "sleeve_displacement.png", "chamber_pressures.png"});
}

} // namespace syncopt::report
