#include "syncopt/report/engagement_report.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <unistd.h>

#include "syncopt/report/results_json.hpp"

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
      {"trace_interval_s", number_or_null(r.trace_interval_s)},
      {"trace_interval_widened", r.trace_interval_widened},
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
  if (r.trace_interval_s && r.trace_interval_widened)
    os << "  trace: sampled every " << std::setprecision(3) << *r.trace_interval_s * 1e3
       << " ms, widened from solver.output_interval_ms to keep at most " << std::setprecision(0) << model::kMaxTraceSamples
       << " samples over solver.max_time_s\n";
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
                      fixed(c.operating.engine_speed_rad_s * model::kRpmPerRadS, 0) + " rpm, oil " +
                      fixed(c.oil.temperature_k - 273.15, 0) + " degC";
  // What the run did not reach is left out, not printed as "-" or "not_reached".
  if (r.alignment_rad) title += ", alignment psi_0 = " + fixed(*r.alignment_rad * 1e3, 2) + " mrad";
  if (r.indexing_case != model::IndexingCase::NotReached) title += ", indexing " + std::string(model::name_of(r.indexing_case));
  return title;
}

std::string engagement_outcome_line(const model::EngagementResult& r) {
  if (r.outcome == model::Outcome::Engaged) return "Outcome: engaged in " + fixed(*r.total_time_s * 1e3, 2) + " ms";
  return std::string("Outcome: ") + model::name_of(r.outcome) + " in " + phase_label(r.final_phase) + " at " +
         fixed(r.end_time_s * 1e3, 2) + " ms";
}

namespace {

// Where a phase's name goes: its row (0 = first) and centre; no two names in a row overlap.
struct PhaseLabel {
  int row = 0;
  double centre_ms = 0;
};

// Names centred on their phases and kept on an axis of `plot_width_px` reaching `axis_end_ms`.
std::vector<PhaseLabel> phase_labels(const std::vector<model::PhaseRecord>& phases, double axis_end_ms, double plot_width_px,
                                     double font_pt, int rows) {
  // Each name centred on its phase but kept on the axis; its extent estimated at 0.7 of the font
  // size a character (the figures' sans font) plus a gap; the first row whose last name ends
  // before it starts, or else the row that frees first.
  const double ms_per_px = axis_end_ms / std::max(plot_width_px, 1.0);
  std::vector<double> row_end(static_cast<std::size_t>(rows), -1e300);
  std::vector<PhaseLabel> out;
  for (const auto& p : phases) {
    const double half_ms = 0.5 * (std::string(phase_label(p.phase)).size() * 0.7 * font_pt + 8.0) * ms_per_px;
    double centre = 0.5 * (p.start_s + p.end_s) * 1e3;
    if (2 * half_ms < axis_end_ms) centre = std::clamp(centre, half_ms, axis_end_ms - half_ms);
    std::size_t chosen = 0;
    for (std::size_t k = 0; k < row_end.size(); ++k) {
      if (row_end[k] <= centre - half_ms) {
        chosen = k;
        break;
      }
      if (row_end[k] < row_end[chosen]) chosen = k;
    }
    row_end[chosen] = centre + half_ms;
    out.push_back({static_cast<int>(chosen), centre});
  }
  return out;
}

// The phases as shaded bands behind the plots (objects belong to every plot of a multiplot) and
// the failure's time as a red line.
std::string phase_bands(const model::EngagementResult& r, double end_ms) {
  std::ostringstream bands;
  int n = 0;
  for (const auto& p : r.phases)
    bands << "set object " << ++n << " rect from " << p.start_s * 1e3 << ", graph 0 to " << p.end_s * 1e3
          << ", graph 1 behind fc rgb '" << phase_fill(p.phase) << "' fs solid 1.0 noborder\n";
  if (r.outcome != model::Outcome::Engaged)
    bands << "set arrow 1 from " << end_ms << ", graph 0 to " << end_ms << ", graph 1 nohead lw 2.5 lc rgb '#c00000' front\n";
  return bands.str();
}

// The phase names in rows at graph heights `row_y` (bottom row first), none overlapping another.
std::string phase_names(const model::EngagementResult& r, double axis_end_ms, double plot_width_px, const std::vector<double>& row_y) {
  constexpr double kFontPt = 9;
  const std::vector<PhaseLabel> labels = phase_labels(r.phases, axis_end_ms, plot_width_px, kFontPt, static_cast<int>(row_y.size()));
  std::ostringstream names;
  for (std::size_t i = 0; i < r.phases.size(); ++i)
    names << "set label " << i + 1 << " " << gnuplot_quote(phase_label(r.phases[i].phase)) << " at " << labels[i].centre_ms << ", graph "
          << row_y[static_cast<std::size_t>(labels[i].row)] << " center font '," << kFontPt << "'\n";
  return names.str();
}

} // namespace

std::vector<Figure> engagement_figures(const model::Case& c, const model::EngagementResult& r, const std::string& csv) {
  const bool failed = r.outcome != model::Outcome::Engaged;
  const double end_ms = std::max(r.end_time_s * 1e3, 1e-3), axis_end_ms = end_ms * 1.02;
  const std::string bands = phase_bands(r, end_ms);
  const bool speeds = !r.trace.empty() && model::given(r.trace.front().gear_speed_rad_s);
  const double p_in_mpa = c.actuator.supply_pressure_pa * 1e-6;
  const std::string title = engagement_title(c, r);
  std::string outcome = engagement_outcome_line(r);
  std::string cause = failed ? r.cause : "";
  if (cause.size() > 110) cause = cause.substr(0, 107) + "...";

  // Every torque positive toward synchronism (the trace's drag column is positive opposing it,
  // so it is drawn negated); a failure between torques adds the capacity and the drag it cites.
  std::string torques = "'trace.csv' using ($1*1e3):8 every ::1 with lines lw 2 lc rgb '#d62728' title 'cone T_C', "
                        "'' using ($1*1e3):9 every ::1 with lines lw 2 lc rgb '#2ca02c' title 'chamfer T_I', "
                        "'' using ($1*1e3):(-$10) every ::1 with lines lw 2 lc rgb '#8c564b' title 'drag -T_D (opposes)'";
  if (r.failure_capacity_nm && r.failure_drag_nm)
    torques += ", " + fixed(*r.failure_capacity_nm, 6) + " with lines lw 2 dt 2 lc rgb '#c00000' title " +
               gnuplot_quote("capacity " + fixed(*r.failure_capacity_nm, 2) + " N m") + ", " +
               fixed(-*r.failure_drag_nm, 6) + " with lines lw 2 dt 4 lc rgb '#8c564b' title " +
               gnuplot_quote("drag cited -" + fixed(*r.failure_drag_nm, 2) + " N m");

  // Five panels on one time axis; margins at fixed screen positions so the axes line up.
  struct Panel {
    std::string ylabel, plot;
  };
  const std::string t = "'trace.csv' using ($1*1e3):";
  const std::vector<Panel> panels = {
      {"sleeve position [mm]", t + "($2*1e3) every ::1 with lines lw 2 lc rgb '#1f77b4' title 'x sleeve'"},
      speeds ? Panel{"speed [rpm]", t + "($7*" + fixed(model::kRpmPerRadS, 9) + ") every ::1 with lines lw 2 lc rgb '#d62728' title 'target gear', " + t +
                                        "(($7-$6)*" + fixed(model::kRpmPerRadS, 9) + ") every ::1 with lines lw 2 lc rgb '#2ca02c' title 'sleeve (output shaft)'"}
             : Panel{"slip [rad/s]", t + "6 every ::1 with lines lw 2 lc rgb '#d62728' title 'slip dw'"},
      {"pressure [MPa]", t + "($4*1e-6) every ::1 with lines lw 2 lc rgb '#1f77b4' title 'P1 (apply)', " + t +
                             "($5*1e-6) every ::1 with lines lw 2 lc rgb '#ff7f0e' title 'P2 (vented)', " + fixed(p_in_mpa, 6) +
                             " with lines lw 1.5 dt 2 lc rgb '#444444' title 'P_IN (supply)'"},
      {"sleeve force [N]", t + "11 every ::1 with lines lw 2 lc rgb '#9467bd' title 'F_H = (P1-P2) A_S'"},
      {"torque toward sync [N m]", torques},
  };
  const Canvas scope{1000, 1100};
  const double left = 0.10, right = 0.76, top = 0.895, bottom = 0.06, strip = 0.045;
  const double height = (top - strip - bottom) / panels.size();
  const std::string names = phase_names(r, axis_end_ms, (right - left) * scope.width_px, {0.20, 0.50, 0.80});

  std::string script;
  for (const std::string ext : {"svg", "png"}) {
    script += begin_figure("engagement", ext, scope);
    script += "set datafile separator ','\nset grid front lc rgb '#bbbbbb'\nset xrange [0:" + fixed(axis_end_ms, 4) + "]\n";
    script += "set lmargin at screen " + fixed(left, 3) + "\nset rmargin at screen " + fixed(right, 3) + "\n";
    script += "set multiplot\n";
    script += "set label 101 " + gnuplot_quote(title) + " at screen 0.5, screen 0.975 center font ',13'\n";
    script += "set label 102 " + gnuplot_quote(outcome) + " at screen 0.5, screen 0.948 center font ',12' tc rgb '" +
              (failed ? "#c00000" : "#1a6b1a") + "'\n";
    if (failed) script += "set label 103 " + gnuplot_quote("Cause: " + cause) + " at screen 0.5, screen 0.922 center font ',10' tc rgb '#c00000'\n";
    script += bands;
    // The phase strip: bands and names, no axes.
    script += "set tmargin at screen " + fixed(top, 3) + "\nset bmargin at screen " + fixed(top - strip, 3) + "\n";
    script += "unset ylabel\nunset ytics\nunset xtics\nunset grid\nset yrange [0:1]\nset key off\nset border 0\n" + names;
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
  // The paper's Figures 4 and 5 in the scope's style: its colours, bands, phase names above the
  // plot and time axis, the shift in the title.
  const Canvas single{900, 560};
  const double single_plot_px = single.width_px - 90.0;
  const std::string above = phase_names(r, axis_end_ms, single_plot_px, {1.03, 1.08, 1.13});
  for (const std::string ext : {"svg", "png"}) {
    const std::string common = "set autoscale\nset xrange [0:" + fixed(axis_end_ms, 4) + "]\nset lmargin 10\nset rmargin 3\nset tmargin 8\nset bmargin -1\n"
                               "set format x '%g'\nset grid front lc rgb '#bbbbbb'\nset datafile separator ','\n" + std::string(kKeyBelow) + bands + above +
                               "set xlabel 'time [ms]'\nset offsets 0, 0, graph 0.05, 0\n";
    const std::string above_names = "set title offset 0, 3\n"; // the title above the rows of phase names
    script += begin_figure("sleeve_displacement", ext, single) + common + title_command("Sleeve displacement: " + title, single) + above_names +
              "set ylabel 'sleeve position [mm]'\nplot 'trace.csv' using ($1*1e3):($2*1e3) every ::1 with lines lw 2 lc rgb '#1f77b4' title 'x sleeve'\n";
    script += begin_figure("chamber_pressures", ext, single) + common + title_command("Chamber pressures: " + title, single) + above_names +
              "set ylabel 'pressure [MPa]'\nplot 'trace.csv' using ($1*1e3):($4*1e-6) every ::1 with lines lw 2 lc rgb '#1f77b4' title 'P1 (apply)', "
              "'' using ($1*1e3):($5*1e-6) every ::1 with lines lw 2 lc rgb '#ff7f0e' title 'P2 (vented)', " + fixed(p_in_mpa, 6) +
              " with lines lw 1.5 dt 2 lc rgb '#444444' title 'P_IN (supply)'\n";
    script += "unset object\nunset arrow\nunset label\nset title offset 0, 0\n";
  }
  return run_gnuplot(script, "trace.csv", csv,
                     {"engagement.svg", "engagement.png", "sleeve_displacement.svg", "chamber_pressures.svg",
                      "sleeve_displacement.png", "chamber_pressures.png"});
}

} // namespace syncopt::report
