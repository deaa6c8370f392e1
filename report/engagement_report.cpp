#include "report/engagement_report.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <unistd.h>

#include "report/results_json.hpp"

namespace syncopt::report {
namespace {


} // namespace

nlohmann::json engagement_to_json(const model::EngagementResult& r) {
  nlohmann::json phases = nlohmann::json::array();
  for (const auto& p : r.phases)
    phases.push_back({{"name", model::name_of(p.phase)}, {"start_s", p.start_s}, {"end_s", p.end_s}});
  nlohmann::json impacts = nlohmann::json::array();
  for (const auto& i : r.impacts) impacts.push_back({{"what", i.what}, {"time_s", i.time_s}, {"energy_loss_j", i.energy_loss_j}});
  nlohmann::json j = {
      {"outcome", model::name_of(r.outcome)},
      {"phase", model::name_of(r.final_phase)},
      {"end_time_s", r.end_time_s},
      {"cause", r.cause},
      {"failure_margin", number_or_null(r.failure_margin)},
      {"total_time_s", number_or_null(r.total_time_s)},
      {"sync_time_s", number_or_null(r.sync_time_s)},
      {"phases", phases},
      {"indexing_case", model::name_of(r.indexing_case)},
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
  os << "outcome: " << model::name_of(r.outcome);
  if (r.outcome == model::Outcome::Engaged) os << " in " << std::setprecision(2) << *r.total_time_s * 1e3 << " ms";
  else os << " in " << model::name_of(r.final_phase) << " at " << std::setprecision(2) << r.end_time_s * 1e3 << " ms: " << r.cause;
  os << "\n\nphase                  start [ms]   end [ms]   length [ms]\n";
  for (const auto& p : r.phases)
    os << "  " << std::left << std::setw(20) << model::name_of(p.phase) << std::right << std::setw(10) << p.start_s * 1e3
       << std::setw(11) << p.end_s * 1e3 << std::setw(12) << (p.end_s - p.start_s) * 1e3 << "\n";
  auto line = [&](const char* what, std::optional<double> v, const char* unit, int precision) {
    os << "  " << std::left << std::setw(36) << what << std::right << std::setw(12) << std::setprecision(precision);
    if (v) os << *v;
    else os << "-";
    os << " " << unit << "\n";
  };
  os << "\n";
  line("synchronisation time", r.sync_time_s ? std::optional(*r.sync_time_s * 1e3) : std::nullopt, "ms", 2);
  line("initial slip", r.initial_slip_rad_s, "rad/s", 2);
  line("slip at cone contact", r.contact_slip_rad_s, "rad/s", 2);
  line("slip at gear chamfers", r.indexing_slip_rad_s, "rad/s", 2);
  os << "  " << std::left << std::setw(36) << "indexing case" << std::right << std::setw(12)
     << model::name_of(r.indexing_case) << "\n";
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

double toward_synchronism(const model::EngagementResult& r) { return r.initial_slip_rad_s > 0 ? -1.0 : 1.0; }

std::string trace_to_csv(const model::EngagementResult& r) {
  // The cone and chamfer torques positive toward synchronism, drag positive opposing it, as in
  // the drag map; the model keeps torques signed on the gear.
  const double toward_sync = toward_synchronism(r);
  std::ostringstream os;
  os << std::setprecision(9);
  os << "time_s,sleeve_position_m,sleeve_speed_m_s,p1_pa,p2_pa,slip_rad_s,gear_speed_rad_s,cone_torque_nm,chamfer_torque_nm,"
        "drag_opposing_nm,sleeve_force_n,phase\n";
  for (const auto& s : r.trace)
    os << s.t_s << "," << s.x_m << "," << s.v_m_s << "," << s.p1_pa << "," << s.p2_pa << "," << s.slip_rad_s << ","
       << s.gear_speed_rad_s << "," << toward_sync * s.cone_torque_nm << "," << toward_sync * s.chamfer_torque_nm << ","
       << -toward_sync * s.drag_torque_nm << "," << s.sleeve_force_n << "," << model::name_of(s.phase) << "\n";
  return os.str();
}

namespace {

// Phase names as an engineer reads them on a scope, and the band colour behind each phase.
const char* phase_label(model::Phase p) {
  static const char* labels[] = {"pressure build-up", "free travel 1", "synchronisation", "unblocking",
                                 "free travel 2",     "indexing",      "final travel"};
  return labels[static_cast<int>(p)];
}
const char* phase_fill(model::Phase p) {
  static const char* fills[] = {"#e8e8e8", "#dbe9f6", "#fde2c8", "#e2f0d9", "#dbe9f6", "#eadcf0", "#f6f1c7"};
  return fills[static_cast<int>(p)];
}

std::string fixed(double v, int precision) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(precision) << v;
  return os.str();
}

} // namespace

std::string engagement_title(const model::Case& c, const model::EngagementResult& r) {
  const int from = c.operating.previous_gear, to = c.gear.number;
  std::string title = "Gear " + std::to_string(to) + ", " + std::to_string(from) + "-" + std::to_string(to) +
                      (from > to ? " downshift" : " upshift") + ", engine " +
                      fixed(c.operating.engine_speed_rad_s * 30 / model::kPi, 0) + " rpm, oil " +
                      fixed(c.oil.temperature_k - 273.15, 0) + " degC, alignment psi_0 = " +
                      (r.alignment_rad ? fixed(*r.alignment_rad * 1e3, 2) + " mrad" : std::string("-")) +
                      ", indexing " + model::name_of(r.indexing_case);
  return title;
}

std::string engagement_outcome_line(const model::EngagementResult& r) {
  if (r.outcome == model::Outcome::Engaged) return "Outcome: engaged in " + fixed(*r.total_time_s * 1e3, 2) + " ms";
  return std::string("Outcome: ") + model::name_of(r.outcome) + " in " + phase_label(r.final_phase) + " at " +
         fixed(r.end_time_s * 1e3, 2) + " ms";
}

std::vector<Figure> engagement_figures(const model::Case& c, const model::EngagementResult& r, const std::string& csv) {
  const bool failed = r.outcome != model::Outcome::Engaged;
  const double end_ms = std::max(r.end_time_s * 1e3, 1e-3);
  // Phases as shaded bands behind every panel (objects belong to every plot of a multiplot).
  std::ostringstream bands;
  int n = 0;
  for (const auto& p : r.phases)
    bands << "set object " << ++n << " rect from " << p.start_s * 1e3 << ", graph 0 to " << p.end_s * 1e3
          << ", graph 1 behind fc rgb '" << phase_fill(p.phase) << "' fs solid 1.0 noborder\n";
  if (failed)
    bands << "set arrow 1 from " << end_ms << ", graph 0 to " << end_ms << ", graph 1 nohead lw 2.5 lc rgb '#c00000' front\n";
  // The phase names on a strip of their own, staggered over three rows so short phases stay readable.
  std::ostringstream names;
  n = 0;
  for (const auto& p : r.phases) {
    ++n;
    names << "set label " << n << " " << gnuplot_quote(phase_label(p.phase)) << " at " << 0.5 * (p.start_s + p.end_s) * 1e3
          << ", graph " << (n % 3 == 1 ? 0.78 : n % 3 == 2 ? 0.50 : 0.22) << " center font ',9'\n";
  }
  const bool speeds = !r.trace.empty() && model::given(r.trace.front().gear_speed_rad_s);
  const double p_in_mpa = c.actuator.supply_pressure_pa * 1e-6;
  const std::string title = engagement_title(c, r);
  std::string outcome = engagement_outcome_line(r);
  std::string cause = failed ? r.cause : "";
  if (cause.size() > 110) cause = cause.substr(0, 107) + "...";

  // Five panels on one time axis; margins at fixed screen positions so the axes line up.
  struct Panel {
    std::string ylabel, plot;
  };
  const std::string t = "'trace.csv' using ($1*1e3):";
  const std::vector<Panel> panels = {
      {"sleeve position [mm]", t + "($2*1e3) every ::1 with lines lw 2 lc rgb '#1f77b4' title 'x sleeve'"},
      speeds ? Panel{"speed [rpm]", t + "($7*9.549296586) every ::1 with lines lw 2 lc rgb '#d62728' title 'target gear', " + t +
                                        "(($7-$6)*9.549296586) every ::1 with lines lw 2 lc rgb '#2ca02c' title 'sleeve (output shaft)'"}
             : Panel{"slip [rad/s]", t + "6 every ::1 with lines lw 2 lc rgb '#d62728' title 'slip dw'"},
      {"pressure [MPa]", t + "($4*1e-6) every ::1 with lines lw 2 lc rgb '#1f77b4' title 'P1 (apply)', " + t +
                             "($5*1e-6) every ::1 with lines lw 2 lc rgb '#ff7f0e' title 'P2 (vented)', " + fixed(p_in_mpa, 6) +
                             " with lines lw 1.5 dt 2 lc rgb '#444444' title 'P_IN (supply)'"},
      {"sleeve force [N]", t + "11 every ::1 with lines lw 2 lc rgb '#9467bd' title 'F_H = (P1-P2) A_S'"},
      {"torque toward sync [N m]", t + "8 every ::1 with lines lw 2 lc rgb '#d62728' title 'cone T_C', " + t +
                           "9 every ::1 with lines lw 2 lc rgb '#2ca02c' title 'chamfer', " + t +
                           "10 every ::1 with lines lw 2 lc rgb '#8c564b' title 'drag T_D, opposing'"},
  };
  const double left = 0.10, right = 0.76, top = 0.895, bottom = 0.06, strip = 0.035;
  const double height = (top - strip - bottom) / panels.size();

  std::string script;
  for (const std::string& term : {std::string("svg size 1000,1100 dynamic font 'sans,11'"), std::string("pngcairo size 1000,1100 font 'sans,10'")}) {
    const std::string ext = term.rfind("svg", 0) == 0 ? "svg" : "png";
    script += "set terminal " + term + " noenhanced\nset output 'engagement." + ext + "'\n";
    script += "set datafile separator ','\nset grid front lc rgb '#bbbbbb'\nset xrange [0:" + fixed(end_ms * 1.02, 4) + "]\n";
    script += "set lmargin at screen " + fixed(left, 3) + "\nset rmargin at screen " + fixed(right, 3) + "\n";
    script += "set multiplot\n";
    script += "set label 101 " + gnuplot_quote(title) + " at screen 0.5, screen 0.975 center font ',13'\n";
    script += "set label 102 " + gnuplot_quote(outcome) + " at screen 0.5, screen 0.948 center font ',12' tc rgb '" +
              (failed ? "#c00000" : "#1a6b1a") + "'\n";
    if (failed) script += "set label 103 " + gnuplot_quote("Cause: " + cause) + " at screen 0.5, screen 0.922 center font ',10' tc rgb '#c00000'\n";
    script += bands.str();
    // The phase strip: bands and names, no axes.
    script += "set tmargin at screen " + fixed(top, 3) + "\nset bmargin at screen " + fixed(top - strip, 3) + "\n";
    script += "unset ylabel\nunset ytics\nunset xtics\nunset grid\nset yrange [0:1]\nset key off\nset border 0\n" + names.str();
    if (failed) script += "set label 104 'X' at " + fixed(end_ms, 4) + ", graph 0.5 center font ',14' tc rgb '#c00000' front\n";
    script += "plot NaN notitle\n";
    script += "unset label\nset border 15\nset grid front lc rgb '#bbbbbb'\nset xtics\nset ytics\nset autoscale y\nset offsets 0, 0, graph 0.08, graph 0.08\n";
    script += "set key outside right top vertical Left reverse samplen 2 font ',10'\n";
    for (std::size_t i = 0; i < panels.size(); ++i) {
      const double panel_top = top - strip - i * height, panel_bottom = panel_top - height;
      const bool last = i + 1 == panels.size();
      script += "set tmargin at screen " + fixed(panel_top, 4) + "\nset bmargin at screen " + fixed(panel_bottom + 0.008, 4) + "\n";
      script += std::string(last ? "set format x '%g'\nset xlabel 'time [ms]'\n" : "set format x ''\nunset xlabel\n");
      script += "set ylabel " + gnuplot_quote(panels[i].ylabel) + "\nplot " + panels[i].plot + "\n";
    }
    script += "unset multiplot\nunset object\nunset arrow\nunset label\nset border 15\nset offsets 0, 0, 0, 0\n";
  }
  // The paper's Figures 4 and 5, for comparison with it.
  std::ostringstream marks;
  n = 0;
  for (const auto& p : r.phases) {
    marks << "set arrow " << ++n << " from " << p.end_s * 1e3 << ", graph 0 to " << p.end_s * 1e3
          << ", graph 1 nohead dt 2 lc rgb '#888888'\n";
    marks << "set label " << n << " '" << model::name_of(p.phase) << "' at " << 0.5 * (p.start_s + p.end_s) * 1e3
          << ", graph " << (n % 2 ? 0.95 : 0.88) << " center font ',8'\n";
  }
  for (const std::string& term : {std::string("svg size 900,500 dynamic"), std::string("pngcairo size 900,500")}) {
    const std::string ext = term.rfind("svg", 0) == 0 ? "svg" : "png";
    script += "set terminal " + term + " noenhanced\nset autoscale\nset lmargin -1\nset rmargin -1\nset tmargin -1\nset bmargin -1\n"
              "set format x '%g'\nset key off\nset grid\n" + marks.str();
    script += "set output 'sleeve_displacement." + ext +
              "'\nset title 'Sleeve displacement'\nset xlabel 'time [ms]'\nset ylabel 'sleeve position [mm]'\n"
              "plot 'trace.csv' using ($1*1e3):($2*1e3) every ::1 with lines lw 2 lc rgb '#1f77b4'\n";
    script += "set output 'chamber_pressures." + ext +
              "'\nset title 'Chamber pressures'\nset key on bottom right\nset ylabel 'pressure [MPa]'\n"
              "plot 'trace.csv' using ($1*1e3):($4*1e-6) every ::1 with lines lw 2 title 'P1 (apply)', "
              "'' using ($1*1e3):($5*1e-6) every ::1 with lines lw 2 title 'P2 (vented)'\nunset key\n";
  }
  return run_gnuplot(script, "trace.csv", csv,
                     {"engagement.svg", "engagement.png", "sleeve_displacement.svg", "chamber_pressures.svg",
                      "sleeve_displacement.png", "chamber_pressures.png"});
}

} // namespace syncopt::report
