#include "report/gear_report.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <set>
#include <sstream>
#include <vector>

#include "cases/case_writer.hpp"
#include "model/drag_torque.hpp"
#include "model/oil.hpp"
#include "report/dimensionless_maps.hpp"
#include "report/engagement_report.hpp"
#include "report/html.hpp"

#ifndef SYNCOPT_DOCS_DIR
#define SYNCOPT_DOCS_DIR "docs"
#endif

namespace syncopt::report {
namespace {

// The theory manual: installed beside the program (share/doc/syncopt), else the source tree's.
std::string docs_dir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path installed = exe.parent_path().parent_path() / "share" / "doc" / "syncopt";
    if (std::filesystem::is_regular_file(installed / "model.md", ec)) return installed.string();
  }
  return SYNCOPT_DOCS_DIR;
}

// Values for people: specific work and power per mm^2 (the code keeps SI).
std::pair<double, std::string> for_people(double value, const std::string& unit) {
  if (unit == "J/m^2") return {value * 1e-6, "J/mm^2"};
  if (unit == "W/m^2") return {value * 1e-6, "W/mm^2"};
  return {value, unit};
}

std::string rounded(double v, int significant = 4) {
  std::ostringstream os;
  os << std::setprecision(significant) << v;
  return os.str();
}

std::string fixed(double v, int decimals) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(decimals) << v;
  return os.str();
}

std::string percent(double margin) { return fixed(margin * 100, 1) + " %"; }

// Green when comfortable, amber when within 10 %, red when violated; the text says it too, so a
// grey print or a colour-blind reader loses nothing.
std::string margin_class(double margin) { return margin < 0 ? "bad" : margin < 0.10 ? "tight" : "ok"; }
std::string margin_mark(double margin) { return margin < 0 ? " \u2717 violated" : margin < 0.10 ? " (tight)" : ""; }

std::string worst_text(const constraints::ConstraintResult& r) {
  if (!r.worst) return "";
  return r.worst->what + ", " + fixed(r.worst->engine_speed_rpm, 0) + " rpm, " + fixed(r.worst->oil_temp_c, 0) + " degC";
}

// Oil temperature on one colour scale for every gear and figure: dark blue (-30 degC) through
// green (40 degC) to dark red (120 degC), every shade dark enough to read on white.
std::string temperature_colour(double t_c) {
  struct Stop {
    double t;
    std::array<int, 3> rgb;
  };
  static const Stop stops[] = {{-30, {0x31, 0x36, 0x95}}, {0, {0x45, 0x75, 0xb4}}, {40, {0x1a, 0x80, 0x3c}},
                               {80, {0xd7, 0x30, 0x27}},  {120, {0x7f, 0x00, 0x00}}};
  const double t = std::clamp(t_c, stops[0].t, stops[4].t);
  int i = 0;
  while (i < 3 && t > stops[i + 1].t) ++i;
  const double f = (t - stops[i].t) / (stops[i + 1].t - stops[i].t);
  std::ostringstream os;
  os << "#" << std::hex << std::setfill('0');
  for (int k = 0; k < 3; ++k) os << std::setw(2) << static_cast<int>(std::lround(stops[i].rgb[k] + f * (stops[i + 1].rgb[k] - stops[i].rgb[k])));
  return os.str();
}

// A figure of the report: its number, caption and files (SVG inline, SVG and PNG written).
struct ReportFigure {
  int number = 0;
  std::string slug, caption, svg, png;
};

std::string figure_file(const ReportFigure& f, const std::string& ext) {
  std::ostringstream os;
  os << "fig" << std::setw(2) << std::setfill('0') << f.number << "_" << f.slug << "." << ext;
  return os.str();
}

const Figure* find(const std::vector<Figure>& figures, const std::string& name) {
  for (const auto& f : figures)
    if (f.name == name) return &f;
  return nullptr;
}

// The gear's peak opposing drag over engine speed, one line per shift direction and oil
// temperature, against its capacity lines: what "feasible?" needs on one page.
std::vector<Figure> drag_map_figure(const constraints::GearAssessment& a) {
  double sync_limit = 0, chamfer_limit = 0;
  for (const auto& r : a.constraints) {
    if (r.name == "sync_capacity") sync_limit = r.limit;
    if (r.name == "block_out") chamfer_limit = r.limit;
  }
  std::set<std::pair<int, long>> series; // (upshift, temperature in mK)
  for (const auto& p : a.map)
    if (p.valid) series.insert({p.upshift ? 1 : 0, std::lround((p.oil_temperature_k - model::kCelsiusToKelvin) * 1000)});
  std::ostringstream data, plot;
  data << std::setprecision(9);
  int block = 0;
  for (const auto& [up, mk] : series) {
    data << "$S" << block << " << EOD\n";
    for (const auto& p : a.map)
      if (p.valid && p.upshift == (up == 1) && std::lround((p.oil_temperature_k - model::kCelsiusToKelvin) * 1000) == mk)
        data << p.engine_rad_s * 30 / model::kPi << " " << p.peak_opposing_nm << " " << std::abs(p.end_opposing_nm) << "\n";
    data << "EOD\n";
    const double t_c = mk / 1000.0;
    plot << (block ? ", " : "") << "$S" << block << " using 1:2 with linespoints pt " << (up ? 5 : 7) << " ps 0.5 lw 2"
         << (up ? " dt 2" : "") << " lc rgb '" << temperature_colour(t_c) << "' title "
         << gnuplot_quote(std::string(up ? "upshift" : "downshift") + ", " + fixed(t_c, 0) + " degC");
    ++block;
  }
  if (block == 0) return {};
  std::ostringstream s;
  s << data.str();
  for (const std::string term : {"svg size 760,440 dynamic", "pngcairo size 760,440"}) {
    const std::string ext = term.rfind("svg", 0) == 0 ? "svg" : "png";
    s << "set terminal " << term << " noenhanced\nset output 'map." << ext << "'\nset grid\nset key outside right top font ',9'\n"
      << "set title " << gnuplot_quote("Gear " + std::to_string(a.design.gear.number) + ": peak opposing drag against the synchroniser's capacity")
      << "\nset xlabel 'engine speed [rpm]'\nset ylabel 'torque [N m]'\nset yrange [0:*]\nset offsets 0, 0, graph 0.08, 0\n"
      << "plot " << plot.str() << ", " << std::setprecision(9) << sync_limit
      << " with lines lw 3 lc rgb '#c00000' title 'T_C,max with margin (sync_capacity)', " << chamfer_limit
      << " with lines lw 3 dt 4 lc rgb '#000000' title 'T_B,max = T_I,max with margin (block_out)'\n";
  }
  return run_gnuplot(s.str(), "unused.dat", "", {"map.svg", "map.png"});
}

// The figures of one gear, numbered from `next`.
std::vector<ReportFigure> gear_figures(const constraints::GearAssessment& a, int& next) {
  const model::Case& c = a.design;
  const std::string g = "gear" + std::to_string(c.gear.number);
  std::vector<ReportFigure> out;
  auto add = [&](const std::string& slug, const std::string& caption, const Figure* svg, const Figure* png) {
    if (!svg) return;
    out.push_back({next++, g + "_" + slug, caption, svg->content, png ? png->content : ""});
  };
  const auto map = drag_map_figure(a);
  add("drag_map", "Gear " + std::to_string(c.gear.number) +
                      ": peak drag opposing synchronisation (T_D,opp) over engine speed for every shift into the gear and "
                      "every mapped oil temperature (one colour scale for all gears), against the cone's synchronising "
                      "capacity T_C,max and the chamfers' T_B,max = T_I,max, each with its margin. A line above a limit "
                      "violates it.",
      find(map, "map.svg"), find(map, "map.png"));
  const auto maps = dimensionless_figures(c, "", true);
  add("pi_c_map", "Gear " + std::to_string(c.gear.number) + ": cone design chart, Pi_C = n_c mu_C / sin(alpha) over cone angle for "
                      "cone friction 0.06-0.16; green is free of cone lock (limit Pi_C = n_c = " + std::to_string(c.cone.count) +
                      "); the design at its dynamic (filled) and static (open) friction, the box its friction scatter.",
      find(maps, "pi_c_map.svg"), find(maps, "pi_c_map.png"));
  add("pi_i_map", "Gear " + std::to_string(c.gear.number) + ": chamfer design chart, Pi_I over chamfer angle for chamfer "
                      "friction 0-0.1 at the design's radius ratio; green blocks until synchronism (Pi_I < Pi_C of the design), "
                      "the box is the friction scatter.",
      find(maps, "pi_i_map.svg"), find(maps, "pi_i_map.png"));
  const auto drag = model::make_shift_drag(c);
  model::SimulationOptions traced;
  traced.record_trace = true;
  const model::EngagementResult r = model::EngagementSimulator(c, *drag, traced).simulate();
  const auto engagement = engagement_figures(c, r, trace_to_csv(r));
  add("engagement", "Gear " + std::to_string(c.gear.number) + ": the design shift simulated (" + engagement_outcome_line(r) +
                        "): sleeve position, gear and sleeve speeds, chamber pressures, sleeve force and the torques on the "
                        "gear, the phases shaded.",
      find(engagement, "engagement.svg"), find(engagement, "engagement.png"));
  return out;
}

// The verdict: which gears fail, which constraint at which worst point, and what restores them.
struct Verdict {
  bool feasible = true;
  std::vector<std::string> lines;    ///< one per failing gear
  std::vector<std::string> fixes;    ///< one per failing gear
};

Verdict verdict_of(const ReportInputs& in) {
  Verdict v;
  for (std::size_t i = 0; i < in.gears.size(); ++i) {
    const auto& a = in.gears[i];
    if (a.feasible) continue;
    v.feasible = false;
    std::ostringstream line;
    line << "Gear " << a.design.gear.number << " fails ";
    bool first = true;
    for (const auto& r : a.constraints) {
      if (r.satisfied()) continue;
      line << (first ? "" : "; ") << r.name << " (margin " << percent(r.margin) << (r.worst ? ", worst at " + worst_text(r) : "") << ")";
      first = false;
    }
    const auto& design = a.shifts.front().result;
    if (design.outcome != model::Outcome::Engaged) {
      line << (first ? "" : "; ") << "its design shift does not engage (" << model::outcome_name(design.outcome) << ")";
    } else if (!a.alignments.all_engaged()) {
      line << (first ? "" : "; ") << "its design shift does not engage at " << a.alignments.runs.size() - a.alignments.engaged() << " of "
           << a.alignments.runs.size() << " tooth alignments (";
      bool first_run = true;
      for (const auto& r : a.alignments.runs)
        if (r.result.outcome != model::Outcome::Engaged) {
          line << (first_run ? "" : ", ") << r.what << ": " << model::outcome_name(r.result.outcome);
          first_run = false;
        }
      line << ")";
    }
    v.lines.push_back(line.str());
    std::ostringstream fix;
    const auto& fixes = i < in.fixes.size() ? in.fixes[i] : std::vector<design::RestoringChange>{};
    bool any = false;
    std::string together; // whatif's last resort: every variable at its bound
    for (const auto& f : fixes) {
      if (f.change.rfind("all three", 0) == 0) {
        together = f.change;
        continue;
      }
      if (!f.found) continue;
      fix << (any ? "; or " : "") << f.change;
      if (model::given(f.engagement_time_s)) fix << " (engages in " << fixed(f.engagement_time_s * 1e3, 1) << " ms)";
      any = true;
    }
    if (!any) {
      fix << "no single change of cone count, chamfer angle, cone size or chamfer pitch circle within the bounds restores it";
      if (!together.empty()) fix << "; " << together;
    }
    v.fixes.push_back("Gear " + std::to_string(a.design.gear.number) + (any ? ", the smallest evaluated change of each kind that restores it alone: " : ": ") + fix.str());
  }
  return v;
}

struct Coverage {
  std::vector<double> temps_c;
  double min_rpm = 0, max_rpm = 0;
  int points = 0, invalid = 0;
  bool cold_checked = false;
};

Coverage coverage_of(const ReportInputs& in) {
  Coverage c;
  std::set<long> temps;
  c.min_rpm = 1e300;
  c.max_rpm = 0;
  for (const auto& a : in.gears)
    for (const auto& p : a.map) {
      ++c.points;
      if (!p.valid) ++c.invalid;
      temps.insert(std::lround((p.oil_temperature_k - model::kCelsiusToKelvin) * 10));
      c.min_rpm = std::min(c.min_rpm, p.engine_rad_s * 30 / model::kPi);
      c.max_rpm = std::max(c.max_rpm, p.engine_rad_s * 30 / model::kPi);
    }
  for (long t : temps) c.temps_c.push_back(t / 10.0);
  c.cold_checked = !c.temps_c.empty() && c.temps_c.front() <= kColdOilC;
  if (c.points == 0) c.min_rpm = 0;
  return c;
}

std::string join_temps(const std::vector<double>& temps) {
  std::string s;
  for (std::size_t i = 0; i < temps.size(); ++i) s += (i ? ", " : "") + rounded(temps[i]);
  return s + " degC";
}

// The inputs: the default gear's resolved case in full, other gears by their differences.
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

constexpr const char* kStyle = R"css(
body{font-family:"DejaVu Sans",Arial,sans-serif;margin:2em auto;max-width:1100px;color:#111;line-height:1.35}
h1{margin:0 0 .3em 0;font-size:1.6em}h2{border-bottom:2px solid #444;padding-bottom:.2em;margin-top:2em}
table{border-collapse:collapse;margin:.8em 0}td,th{border:1px solid #999;padding:3px 7px;text-align:right;vertical-align:top}
th{background:#eee}td.l,th.l{text-align:left}
td.ok{background:#bfe5bf}td.tight{background:#f8e1a0}td.bad{background:#f4b6b6;font-weight:bold}
.banner{border:3px solid;padding:.8em 1.2em;margin:1em 0;border-radius:4px}
.banner.pass{border-color:#1a6b1a;background:#e6f4e6}.banner.fail{border-color:#c00000;background:#fdeaea}
.banner .verdict{font-size:1.35em;font-weight:bold;margin:.2em 0}
.warning{border-left:6px solid #d08000;background:#fff4dc;padding:.5em 1em;margin:1em 0}
figure{margin:1.2em 0;break-inside:avoid;page-break-inside:avoid}figure svg{max-width:100%;height:auto;display:block}
figcaption{font-size:.92em;color:#222;margin-top:.3em}figcaption b{color:#000}
pre{font-size:.8em;background:#f6f6f6;padding:.6em;overflow-x:auto}
dl.prov{display:grid;grid-template-columns:max-content 1fr;gap:.1em 1em}dl.prov dt{font-weight:bold}dl.prov dd{margin:0;font-family:monospace;word-break:break-all}
@media print{
  @page{size:A4;margin:14mm 12mm}
  body{margin:0;max-width:none;font-size:9.5pt}
  *{-webkit-print-color-adjust:exact;print-color-adjust:exact}
  h2{break-before:page;page-break-before:always}
  table,figure,.banner{break-inside:avoid;page-break-inside:avoid}
  figure svg{max-height:235mm;width:auto;max-width:100%}
  pre{white-space:pre-wrap}
}
)css";

} // namespace

GearReport gear_report(const ReportInputs& in) {
  const cases::CaseSet& set = *in.set;
  const Verdict verdict = verdict_of(in);
  const Coverage coverage = coverage_of(in);
  const Provenance& p = in.provenance;
  std::ostringstream md, html;
  GearReport out;

  // Title, verdict banner, coverage, provenance.
  md << "# Synchroniser feasibility report\n\nCase: `" << set.source << "`" << (set.name.empty() ? "" : " (" + set.name + ")") << "\n\n";
  html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
       << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>syncopt feasibility report: "
       << html_escape(set.name.empty() ? set.source : set.name) << "</title>\n<style>" << kStyle << "</style></head><body>\n";
  html << "<section id=\"verdict\" class=\"banner " << (verdict.feasible ? "pass" : "fail") << "\">\n<h1>Synchroniser feasibility report</h1>\n"
       << "<p>Case <code>" << html_escape(set.source) << "</code>" << (set.name.empty() ? "" : ": " + html_escape(set.name)) << "</p>\n"
       << "<p class=\"verdict\">Verdict: " << (verdict.feasible ? "every gear is feasible" : "INFEASIBLE") << "</p>\n";
  md << "**Verdict: " << (verdict.feasible ? "every gear is feasible" : "INFEASIBLE") << "**\n\n";
  if (!verdict.feasible) {
    html << "<ul class=\"failures\">\n";
    for (const auto& l : verdict.lines) {
      html << "<li>" << html_escape(l) << "</li>\n";
      md << "- " << md_cell(l) << "\n";
    }
    html << "</ul>\n<p><b>Fix:</b></p><ul class=\"fixes\">\n";
    md << "\nFix:\n\n";
    for (const auto& f : verdict.fixes) {
      html << "<li>" << html_escape(f) << "</li>\n";
      md << "- " << md_cell(f) << "\n";
    }
    html << "</ul>\n";
  }
  html << "</section>\n";
  const std::string covered = "Drag maps cover oil at " + join_temps(coverage.temps_c) + " and engine speeds " +
                              fixed(coverage.min_rpm, 0) + "-" + fixed(coverage.max_rpm, 0) + " rpm, every shift into each gear (" +
                              std::to_string(coverage.points) + " points" +
                              (coverage.invalid ? ", " + std::to_string(coverage.invalid) + " without an idle equilibrium" : "") + ").";
  html << "<section id=\"coverage\"><h2 style=\"break-before:auto\">What was checked</h2><p>" << html_escape(covered) << "</p>\n";
  md << "\n## What was checked\n\n" << covered << "\n";
  if (!coverage.cold_checked) {
    const std::string warn = "Cold oil was not checked: no drag map at or below " + rounded(kColdOilC) +
                             " degC. Cold-start drag is several times the warm drag and decides block-out and "
                             "synchronising capacity; run `syncopt check --oil-temp 40,-20` (or `whatif --oil-temp -20`).";
    html << "<p class=\"warning\" id=\"cold-warning\"><b>Warning:</b> " << html_escape(warn) << "</p>\n";
    md << "\n> **Warning:** " << warn << "\n";
  }
  html << "<p>Margins are (limit - value) / limit: positive is satisfied, the number says how much room is left. "
       << "Green: more than 10 % left; amber, marked (tight): within 10 %; red, marked \u2717 violated: violated.</p>\n</section>\n";
  md << "\nMargins are (limit - value) / limit: positive is satisfied; (tight) marks one within 10 %, \u2717 one violated.\n";
  html << "<section id=\"provenance\"><h2 style=\"break-before:auto\">Provenance</h2><dl class=\"prov\">"
       << "<dt>syncopt</dt><dd>" << html_escape(p.version) << ", commit " << html_escape(p.git_commit) << "</dd>"
       << "<dt>command line</dt><dd>" << html_escape(p.command_line) << "</dd><dt>date (UTC)</dt><dd>" << html_escape(p.date_utc)
       << "</dd><dt>case SHA-256</dt><dd>" << p.case_sha256 << "</dd><dt>model</dt><dd><a href=\"file://" << html_escape(docs_dir())
       << "/model.md\">docs/model.md</a> and <a href=\"file://" << html_escape(docs_dir())
       << "/drag.md\">docs/drag.md</a>, syncopt's theory manual (sections and equations (M1)..., (D1)... cited there)</dd></dl></section>\n";
  md << "\n## Provenance\n\n| | |\n|---|---|\n| syncopt | " << p.version << ", commit " << p.git_commit << " |\n| command line | `"
     << md_cell(p.command_line) << "` |\n| date (UTC) | " << p.date_utc << " |\n| case SHA-256 | `" << p.case_sha256
     << "` |\n| model | docs/model.md and docs/drag.md, syncopt's theory manual |\n";

  // Summary: gears x constraints.
  html << "<section id=\"summary\"><h2 style=\"break-before:auto\">Summary</h2>\n<table><tr><th>gear</th><th>verdict</th><th>engagement [ms]</th>";
  md << "\n## Summary\n\n| gear | verdict | engagement [ms] |";
  for (const auto& r : in.gears.front().constraints) {
    md << " " << r.name << " |";
    html << "<th>" << r.name << "</th>";
  }
  md << "\n|---|---|---|";
  for (size_t i = 0; i < in.gears.front().constraints.size(); ++i) md << "---|";
  md << "\n";
  html << "</tr>\n";
  for (const auto& a : in.gears) {
    const std::string t = model::given(a.engagement_time_s) ? fixed(a.engagement_time_s * 1e3, 1)
                                                            : model::outcome_name(a.shifts.front().result.outcome);
    md << "| " << a.design.gear.number << " | " << (a.feasible ? "feasible" : "**infeasible**") << " | " << t << " |";
    html << "<tr><td>" << a.design.gear.number << "</td><td class=\"" << (a.feasible ? "ok" : "bad") << "\">"
         << (a.feasible ? "feasible" : "\u2717 infeasible") << "</td><td>" << t << "</td>";
    for (const auto& r : a.constraints) {
      md << " " << percent(r.margin) << margin_mark(r.margin) << " |";
      html << "<td class=\"" << margin_class(r.margin) << "\">" << percent(r.margin) << margin_mark(r.margin) << "</td>";
    }
    md << "\n";
    html << "</tr>\n";
  }
  html << "</table></section>\n";

  int next_figure = 1;
  for (std::size_t gi = 0; gi < in.gears.size(); ++gi) {
    const auto& a = in.gears[gi];
    const model::Case& c = a.design;
    const auto& shift = a.shifts.front();
    std::ostringstream design;
    design << "Design: cone " << rounded(c.cone.angle_rad * 180 / model::kPi) << " deg, mean diameter " << rounded(2e3 * c.cone.mean_radius_m)
           << " mm, " << c.cone.count << " cone(s); chamfer " << rounded(c.chamfer.angle_rad * 180 / model::kPi) << " deg, pitch diameter "
           << rounded(2e3 * c.chamfer.pitch_radius_m) << " mm. Simulated: " << shift.what << " at " << fixed(shift.engine_speed_rpm, 0)
           << " rpm, " << fixed(shift.oil_temp_c, 0) << " degC: " << model::outcome_name(shift.result.outcome)
           << (model::given(shift.result.total_time_s) ? " in " + fixed(shift.result.total_time_s * 1e3, 1) + " ms" : "") << ".";
    md << "\n## Gear " << c.gear.number << (a.feasible ? "" : " (infeasible)") << "\n\n" << design.str()
       << "\n\n| constraint | margin | value | limit | unit | worst point | detail |\n|---|---|---|---|---|---|---|\n";
    html << "<section class=\"gear\" id=\"gear-" << c.gear.number << "\"><h2>Gear " << c.gear.number << (a.feasible ? "" : " \u2717 infeasible")
         << "</h2>\n<p>" << html_escape(design.str()) << "</p>\n<table><tr><th class=\"l\">constraint</th><th>margin</th><th>value</th><th>limit</th>"
         << "<th class=\"l\">unit</th><th class=\"l\">worst point</th><th class=\"l\">detail</th></tr>\n";
    for (const auto& r : a.constraints) {
      const auto [value, unit] = for_people(r.value, r.unit);
      const double limit = for_people(r.limit, r.unit).first;
      md << "| " << r.name << " | " << percent(r.margin) << margin_mark(r.margin) << " | " << rounded(value) << " | " << rounded(limit)
         << " | " << unit << " | " << worst_text(r) << " | " << md_cell(r.detail) << " |\n";
      html << "<tr><td class=\"l\">" << r.name << "</td><td class=\"" << margin_class(r.margin) << "\">" << percent(r.margin)
           << margin_mark(r.margin) << "</td><td>" << rounded(value) << "</td><td>" << rounded(limit) << "</td><td class=\"l\">"
           << html_escape(unit) << "</td><td class=\"l\">" << html_escape(worst_text(r)) << "</td><td class=\"l\">" << html_escape(r.detail)
           << "</td></tr>\n";
    }
    html << "</table>\n";
    for (const ReportFigure& f : gear_figures(a, next_figure)) {
      const std::string svg_name = figure_file(f, "svg"), png_name = figure_file(f, "png");
      html << "<figure id=\"figure-" << f.number << "\">" << inline_svg(f.svg, f.number) << "<figcaption><b>Figure " << f.number
           << ".</b> " << html_escape(f.caption) << " Files: " << svg_name << ", " << png_name << ".</figcaption></figure>\n";
      md << "\n![Figure " << f.number << "](" << svg_name << ")\n\n**Figure " << f.number << ".** " << f.caption << "\n";
      out.figures.push_back({svg_name, f.svg});
      if (!f.png.empty()) out.figures.push_back({png_name, f.png});
    }
    if (gi < in.sensitivities.size()) {
      const design::GearSensitivity& g = in.sensitivities[gi];
      md << "\nSensitivities of the design shift's engagement time over 4 tooth alignments (" << fixed(g.objective_s * 1e3, 2)
         << " ms), ranked by |elasticity| (central differences; margins of closed-form constraints analytic):\n\n"
         << "| parameter | value | unit | d t / d p [ms per unit] | elasticity | margin most affected |\n|---|---|---|---|---|---|\n";
      html << "<h3>Sensitivities</h3>\n<p>Of the design shift's engagement time over 4 tooth alignments (" << fixed(g.objective_s * 1e3, 2)
           << " ms), ranked by |elasticity| = (dt/t)/(dp/p).</p>\n<table><tr><th class=\"l\">parameter</th><th>value</th><th class=\"l\">unit</th>"
           << "<th>d t / d p [ms per unit]</th><th>elasticity</th><th class=\"l\">margin most affected [per unit]</th></tr>\n";
      for (const design::ParameterSensitivity& s : g.parameters) {
        const design::MarginDerivative* most = design::most_affected(s);
        std::ostringstream d, margin;
        d << std::scientific << std::setprecision(3) << s.d_objective * 1e3;
        if (most) margin << most->constraint << " (" << std::scientific << std::setprecision(2) << most->derivative << ")";
        md << "| " << s.key << " | " << rounded(s.value, 6) << " | " << s.unit << " | " << d.str() << " | " << fixed(s.elasticity, 3)
           << " | " << margin.str() << " |\n";
        html << "<tr><td class=\"l\">" << s.key << "</td><td>" << rounded(s.value, 6) << "</td><td class=\"l\">" << html_escape(s.unit)
             << "</td><td>" << d.str() << "</td><td>" << fixed(s.elasticity, 3) << "</td><td class=\"l\">" << html_escape(margin.str())
             << "</td></tr>\n";
      }
      html << "</table>\n";
    }
    html << "</section>\n";
  }

  // Appendix: the inputs with units, and what the case assumes.
  const model::Case& reference = set.gear(set.default_gear);
  const std::vector<std::string> reference_lines = lines_of(cases::case_to_text(reference));
  html << "<section id=\"inputs\"><h2>Inputs</h2>\n<p>The resolved case of gear " << reference.gear.number
       << " (the default gear), every value with its unit; the other gears list only what differs.</p>\n<pre>";
  md << "\n## Inputs\n\nThe resolved case of gear " << reference.gear.number << " (the default gear); the other gears list only what differs.\n\n```\n";
  for (const auto& l : reference_lines) {
    html << html_escape(l) << "\n";
    md << l << "\n";
  }
  html << "</pre>\n";
  md << "```\n";
  for (const model::Case& c : set.gears) {
    if (c.gear.number == reference.gear.number) continue;
    const std::vector<std::string> lines = lines_of(cases::case_to_text(c));
    std::vector<std::string> differs;
    for (const auto& l : lines)
      if (std::find(reference_lines.begin(), reference_lines.end(), l) == reference_lines.end()) differs.push_back(l);
    html << "<h3>Gear " << c.gear.number << ", where it differs</h3><pre>";
    md << "\nGear " << c.gear.number << ", where it differs:\n\n```\n";
    for (const auto& l : differs) {
      html << html_escape(l) << "\n";
      md << l << "\n";
    }
    html << "</pre>\n";
    md << "```\n";
  }
  html << "<h3 id=\"assumed\">Values the case marks as assumed</h3>\n";
  md << "\n### Values the case marks as assumed\n\n";
  if (in.assumed.empty()) {
    html << "<p>None are marked (or the case file could not be read again).</p>\n";
    md << "None are marked.\n";
  } else {
    html << "<table><tr><th class=\"l\">key</th><th class=\"l\">value</th><th class=\"l\">reason, as the case gives it</th><th>line</th></tr>\n";
    md << "| key | value | reason | line |\n|---|---|---|---|\n";
    for (const auto& v : in.assumed) {
      html << "<tr><td class=\"l\"><code>" << html_escape(v.key) << "</code></td><td class=\"l\">" << html_escape(v.value)
           << "</td><td class=\"l\">" << html_escape(v.reason) << "</td><td>" << v.line << "</td></tr>\n";
      md << "| `" << md_cell(v.key) << "` | " << md_cell(v.value) << " | " << md_cell(v.reason) << " | " << v.line << " |\n";
    }
    html << "</table>\n";
  }
  html << "</section>\n</body></html>\n";
  out.markdown = md.str();
  out.html = html.str();
  return out;
}

} // namespace syncopt::report
