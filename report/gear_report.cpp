#include "report/gear_report.hpp"

#include <iomanip>
#include <sstream>
#include <vector>

#include "report/dimensionless_maps.hpp"
#include "report/engagement_report.hpp"
#include "model/drag_torque.hpp"
#include "model/oil.hpp"

namespace syncopt::report {
namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char ch : s) {
    if (ch == '<') out += "&lt;";
    else if (ch == '>') out += "&gt;";
    else if (ch == '&') out += "&amp;";
    else if (ch == '"') out += "&quot;";
    else out += ch;
  }
  return out;
}

// An SVG file's <svg> element, to inline in HTML.
// gnuplot names the same elements in every SVG (gnuplot_canvas, gpPt0, ...): inline, each
// figure's ids and the references to them get the figure's own prefix, so the page has no
// duplicate ids and no figure picks up another's markers.
std::string inline_svg(const std::string& svg, int figure) {
  const auto start = svg.find("<svg");
  if (start == std::string::npos) return "";
  std::string out = svg.substr(start);
  std::vector<std::string> ids;
  for (const char* open : {"id=\"", "id='"}) {
    const char close = open[3];
    for (std::size_t at = out.find(open); at != std::string::npos; at = out.find(open, at + 4)) {
      const std::size_t end = out.find(close, at + 4);
      if (end != std::string::npos) ids.push_back(out.substr(at + 4, end - at - 4));
    }
  }
  const std::string prefix = "f" + std::to_string(figure) + "-";
  auto replace_all = [&out](const std::string& from, const std::string& to) {
    for (std::size_t at = out.find(from); at != std::string::npos; at = out.find(from, at + to.size())) out.replace(at, from.size(), to);
  };
  for (const std::string& id : ids) {
    for (const char* q : {"\"", "'"}) {
      replace_all(std::string("id=") + q + id + q, std::string("id=") + q + prefix + id + q);
      replace_all("#" + id + q, "#" + prefix + id + q);
    }
    replace_all("#" + id + ")", "#" + prefix + id + ")");
  }
  return out;
}

// Markdown table cells cannot hold a bare '|'.
std::string md_cell(const std::string& s) {
  std::string out;
  for (char ch : s) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
  return out;
}

// Values for people: specific work and power per mm^2 (the code keeps SI).
std::pair<double, std::string> for_people(double value, const std::string& unit) {
  if (unit == "J/m^2") return {value * 1e-6, "J/mm^2"};
  if (unit == "W/m^2") return {value * 1e-6, "W/mm^2"};
  return {value, unit};
}

std::string percent(double margin) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(1) << margin * 100 << " %";
  return os.str();
}

// Green when comfortable, amber when within 10 %, red when violated.
std::string colour(double margin) { return margin < 0 ? "#f4b6b6" : margin < 0.10 ? "#f8e1a0" : "#bfe5bf"; }

std::string drag_map_svg(const constraints::GearAssessment& a) {
  std::ostringstream data;
  data << std::setprecision(9);
  for (const auto& p : a.map)
    if (p.valid)
      data << (p.upshift ? "up" : "down") << "," << p.oil_temperature_k - model::kCelsiusToKelvin << ","
           << p.engine_rad_s * 60 / (2 * model::kPi) << "," << p.peak_opposing_nm << "," << std::abs(p.end_opposing_nm) << "\n";
  double sync_limit = 0, chamfer_limit = 0;
  for (const auto& r : a.constraints) {
    if (r.name == "sync_capacity") sync_limit = r.limit;
    if (r.name == "block_out") chamfer_limit = r.limit;
  }
  std::ostringstream s;
  s << "set terminal svg size 760,420 dynamic noenhanced\nset output 'map.svg'\nset datafile separator ','\nset grid\n"
    << "set key outside right\nset title 'Gear " << a.design.gear.number
    << ": peak opposing drag against the synchroniser limits'\nset xlabel 'engine speed [rpm]'\nset ylabel 'torque [N m]'\n"
    << "plot 'map.csv' using 3:(stringcolumn(1) eq 'down' ? $4 : 1/0) with linespoints pt 7 ps 0.4 title 'T_D,opp downshift', "
    << "'' using 3:(stringcolumn(1) eq 'up' ? $4 : 1/0) with linespoints pt 5 ps 0.4 title 'T_D,opp upshift', "
    << "'' using 3:5 with linespoints pt 6 ps 0.6 lw 1.5 lc rgb '#2ca02c' title '|T_D| at synchronism', " << sync_limit
    << " with lines lw 2 lc rgb 'red' title 'T_C,max with margin', " << chamfer_limit
    << " with lines lw 2 dt 2 lc rgb 'blue' title 'T_B,max = T_I,max with margin'\n";
  const auto figures = run_gnuplot(s.str(), "map.csv", data.str(), {"map.svg"});
  return figures.empty() ? "" : figures.front().content;
}

std::string trace_svg(const model::Case& c) {
  const auto drag = model::make_shift_drag(c);
  model::SimulationOptions traced;
  traced.record_trace = true;
  const model::EngagementResult r = model::EngagementSimulator(c, *drag, traced).simulate();
  for (const auto& f : engagement_figures(c, r, trace_to_csv(r)))
    if (f.name == "engagement.svg") return f.content;
  return "";
}

} // namespace

namespace {

// The ranked sensitivities of one gear: markdown and HTML tables with the same rows.
void sensitivity_section(const design::GearSensitivity& g, std::ostringstream& md, std::ostringstream& html) {
  md << "\nSensitivities of the design shift's engagement time over 4 tooth alignments (" << std::fixed << std::setprecision(2) << g.objective_s * 1e3
     << " ms), ranked by |elasticity| (central differences; margins of closed-form constraints analytic):\n\n"
     << "| parameter | value | unit | d t / d p [ms per unit] | elasticity | margin most affected |\n|---|---|---|---|---|---|\n";
  html << "<h3>Sensitivities</h3>\n<p>Of the design shift's engagement time over 4 tooth alignments (" << std::fixed << std::setprecision(2) << g.objective_s * 1e3
       << " ms), ranked by |elasticity| = (dt/t)/(dp/p).</p>\n<table><tr><th>parameter</th><th>value</th><th>unit</th>"
       << "<th>d t / d p [ms per unit]</th><th>elasticity</th><th>margin most affected</th></tr>\n";
  for (const design::ParameterSensitivity& p : g.parameters) {
    const design::MarginDerivative* most = design::most_affected(p);
    std::ostringstream value, d, e, margin;
    value << std::setprecision(6) << p.value;
    d << std::scientific << std::setprecision(3) << p.d_objective * 1e3;
    e << std::fixed << std::setprecision(3) << p.elasticity;
    if (most) margin << most->constraint << " (" << std::scientific << std::setprecision(2) << most->derivative << " per unit)";
    md << "| " << p.key << " | " << value.str() << " | " << p.unit << " | " << d.str() << " | " << e.str() << " | " << margin.str() << " |\n";
    html << "<tr><td class=\"l\">" << p.key << "</td><td>" << value.str() << "</td><td>" << escape(p.unit) << "</td><td>" << d.str()
         << "</td><td>" << e.str() << "</td><td class=\"l\">" << escape(margin.str()) << "</td></tr>\n";
  }
  html << "</table>\n";
}

} // namespace

GearReport gear_report(const cases::CaseSet& set, const std::vector<constraints::GearAssessment>& gears,
                       const std::vector<design::GearSensitivity>& sensitivities) {
  bool feasible = true;
  for (const auto& a : gears) feasible = feasible && a.feasible;
  std::ostringstream md, html;
  md << "# Synchroniser feasibility report\n\nCase: `" << set.source << "`" << (set.name.empty() ? "" : " (" + set.name + ")")
     << "\n\n**Verdict: " << (feasible ? "every gear is feasible" : "INFEASIBLE") << "**\n\n"
     << "Margins are (limit - value) / limit: positive means satisfied, and the number says how much room is left.\n\n";
  html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>syncopt feasibility report</title>\n"
       << "<style>body{font-family:sans-serif;margin:2em;max-width:1100px}table{border-collapse:collapse;margin:1em 0}"
       << "td,th{border:1px solid #999;padding:4px 8px;text-align:right}th{background:#eee}td.l{text-align:left}"
       << "figure{margin:1em 0}</style></head><body>\n<h1>Synchroniser feasibility report</h1>\n<p>Case: <code>"
       << escape(set.source) << "</code> " << escape(set.name) << "</p>\n<p><strong>Verdict: "
       << (feasible ? "every gear is feasible" : "INFEASIBLE") << "</strong></p>\n"
       << "<p>Margins are (limit - value) / limit: positive means satisfied. Green: more than 10 % left; amber: within 10 %; red: violated.</p>\n";

  // Summary: gears x constraints.
  md << "| gear | verdict | engagement [ms] |";
  html << "<table><tr><th>gear</th><th>verdict</th><th>engagement [ms]</th>";
  for (const auto& r : gears.front().constraints) {
    md << " " << r.name << " |";
    html << "<th>" << r.name << "</th>";
  }
  md << "\n|---|---|---|";
  for (size_t i = 0; i < gears.front().constraints.size(); ++i) md << "---|";
  md << "\n";
  html << "</tr>\n";
  for (const auto& a : gears) {
    std::ostringstream t;
    if (model::given(a.engagement_time_s)) t << std::fixed << std::setprecision(1) << a.engagement_time_s * 1e3;
    else t << model::outcome_name(a.shifts.front().result.outcome);
    md << "| " << a.design.gear.number << " | " << (a.feasible ? "feasible" : "**infeasible**") << " | " << t.str() << " |";
    html << "<tr><td>" << a.design.gear.number << "</td><td style=\"background:" << (a.feasible ? "#bfe5bf" : "#f4b6b6")
         << "\">" << (a.feasible ? "feasible" : "infeasible") << "</td><td>" << t.str() << "</td>";
    for (const auto& r : a.constraints) {
      md << " " << percent(r.margin) << (r.satisfied() ? "" : " (violated)") << " |";
      html << "<td style=\"background:" << colour(r.margin) << "\">" << percent(r.margin) << "</td>";
    }
    md << "\n";
    html << "</tr>\n";
  }
  html << "</table>\n";

  int figure = 0; // figures numbered through the page
  for (std::size_t gi = 0; gi < gears.size(); ++gi) {
    const auto& a = gears[gi];
    const model::Case& c = a.design;
    md << "\n## Gear " << c.gear.number << "\n\nDesign: cone " << c.cone.angle_rad * 180 / model::kPi << " deg, mean diameter "
       << 2e3 * c.cone.mean_radius_m << " mm, " << c.cone.count << " cone(s); chamfer " << c.chamfer.angle_rad * 180 / model::kPi
       << " deg, pitch diameter " << 2e3 * c.chamfer.pitch_radius_m << " mm. Simulated " << a.shifts.front().what << " at " << a.shifts.front().engine_speed_rpm << " rpm, "
       << a.shifts.front().oil_temp_c << " degC: " << model::outcome_name(a.shifts.front().result.outcome) << ".\n\n| constraint | margin | value | limit | unit | worst point | detail |\n|---|---|---|---|---|---|---|\n";
    html << "<h2>Gear " << c.gear.number << "</h2>\n<p>Design: cone " << c.cone.angle_rad * 180 / model::kPi << " deg, mean diameter "
         << 2e3 * c.cone.mean_radius_m << " mm, " << c.cone.count << " cone(s); chamfer " << c.chamfer.angle_rad * 180 / model::kPi
         << " deg, pitch diameter " << 2e3 * c.chamfer.pitch_radius_m << " mm. Simulated " << escape(a.shifts.front().what)
         << " at " << a.shifts.front().engine_speed_rpm << " rpm, " << a.shifts.front().oil_temp_c << " degC: "
         << model::outcome_name(a.shifts.front().result.outcome)
         << ".</p>\n<table><tr><th>constraint</th><th>margin</th><th>value</th><th>limit</th><th>unit</th><th>worst point</th><th>detail</th></tr>\n";
    for (const auto& r : a.constraints) {
      std::ostringstream worst;
      if (r.worst)
        worst << r.worst->what << ", " << std::fixed << std::setprecision(0) << r.worst->engine_speed_rpm << " rpm, "
              << r.worst->oil_temp_c << " degC";
      const auto [value, unit] = for_people(r.value, r.unit);
      const double limit = for_people(r.limit, r.unit).first;
      md << "| " << r.name << " | " << percent(r.margin) << " | " << value << " | " << limit << " | " << unit << " | "
         << worst.str() << " | " << md_cell(r.detail) << " |\n";
      html << "<tr><td class=\"l\">" << r.name << "</td><td style=\"background:" << colour(r.margin) << "\">" << percent(r.margin)
           << "</td><td>" << value << "</td><td>" << limit << "</td><td>" << escape(unit) << "</td><td class=\"l\">"
           << escape(worst.str()) << "</td><td class=\"l\">" << escape(r.detail) << "</td></tr>\n";
    }
    html << "</table>\n";
    if (gi < sensitivities.size()) sensitivity_section(sensitivities[gi], md, html);
    const std::string map = drag_map_svg(a), trace = trace_svg(c);
    if (!map.empty()) html << "<figure>" << inline_svg(map, ++figure) << "<figcaption>Drag map of gear " << c.gear.number << "</figcaption></figure>\n";
    for (const auto& f : dimensionless_figures(c, "", false))
      html << "<figure>" << inline_svg(f.content, ++figure) << "<figcaption>" << f.name << "</figcaption></figure>\n";
    if (!trace.empty()) html << "<figure>" << inline_svg(trace, ++figure) << "<figcaption>Engagement of the design shift</figcaption></figure>\n";
  }
  html << "</body></html>\n";
  return {md.str(), html.str()};
}

} // namespace syncopt::report
