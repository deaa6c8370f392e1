#include "syncopt/report/gear_report.hpp"
#include "syncopt/report/transmission_page.hpp"
#include "syncopt/report/fixes.hpp"
#include "syncopt/report/knob_table.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>
#include <vector>

#include "syncopt/cases/assumptions.hpp"
#include "syncopt/cases/case_writer.hpp"
#include "syncopt/constraints/names.hpp"
#include "syncopt/constraints/registry.hpp"
#include "syncopt/model/design_variables.hpp"
#include "syncopt/model/drag_torque.hpp"
#include "syncopt/model/oil.hpp"
#include "syncopt/report/dimensionless_maps.hpp"
#include "syncopt/report/engagement_report.hpp"
#include "syncopt/report/document.hpp"
#include "syncopt/report/window_figure.hpp"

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

// A constraint row as people read it: a design variable's own bound (geometry's cone_angle_min,
// ...) in the case file's unit (degrees, mm of diameter) and, where the design sits on it, "at its
// lower bound"; the rest as for_people gives it.
struct ShownRow {
  double value, limit;
  std::string unit, detail;
};
ShownRow shown_row(const constraints::ConstraintResult& r) {
  const auto [value, unit] = for_people(r.value, r.unit);
  ShownRow out{value, for_people(r.limit, r.unit).first, unit, r.detail};
  for (const model::DesignVariableInfo& v : model::design_variables())
    for (const bool lower : {true, false})
      if (r.condition == std::string(v.condition) + (lower ? "_min" : "_max")) {
        out.value = r.value / v.si_per_unit;
        out.limit = r.limit / v.si_per_unit;
        out.unit = std::string(v.unit);
        if (std::abs(r.margin) < 5e-4) {
          const std::size_t figures = r.detail.find(" (");
          out.detail = std::string(v.quantity) + " at its " + (lower ? "lower" : "upper") + " bound" +
                       (figures == std::string::npos ? "" : r.detail.substr(figures));
        }
      }
  return out;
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

} // namespace

DragChart drag_chart(const constraints::GearAssessment& a) {
  DragChart chart;
  for (const auto& r : a.constraints) {
    if (r.name == constraints::names::kSyncCapacity) chart.sync_limit_nm = r.limit;
    if (r.name == constraints::names::kBlockOut) chart.block_out_limit_nm = r.limit;
    if (r.name == constraints::names::kIndexing) chart.indexing_limit_nm = r.limit;
  }
  std::set<std::pair<int, long>> keys; // (upshift, temperature in mK)
  for (const auto& p : a.map)
    if (p.valid) keys.insert({p.upshift ? 1 : 0, std::lround((p.oil_temperature_k - model::kCelsiusToKelvin) * 1000)});
  for (const auto& [up, mk] : keys) {
    DragChart::Series s;
    s.upshift = up == 1;
    s.oil_temp_c = mk / 1000.0;
    for (const auto& p : a.map)
      if (p.valid && p.upshift == s.upshift && std::lround((p.oil_temperature_k - model::kCelsiusToKelvin) * 1000) == mk) {
        s.engine_rpm.push_back(p.engine_rad_s * model::kRpmPerRadS);
        s.peak_opposing_nm.push_back(p.peak_opposing_nm);
        s.at_synchronism_nm.push_back(std::abs(p.end_opposing_nm));
      }
    chart.series.push_back(std::move(s));
  }
  return chart;
}

namespace {

// The chart over engine speed: each series' peak drag (filled points) against T_C,max and its
// drag at synchronism (open points, thin) against T_B,max = T_I,max: each line against the limit
// that checks it.
std::vector<Figure> drag_map_figure(const constraints::GearAssessment& a) {
  const DragChart chart = drag_chart(a);
  if (chart.series.empty()) return {};
  std::ostringstream data, plot;
  data << std::setprecision(9);
  int block = 0;
  for (const DragChart::Series& s : chart.series) {
    data << "$S" << block << " << EOD\n";
    for (std::size_t i = 0; i < s.engine_rpm.size(); ++i)
      data << s.engine_rpm[i] << " " << s.peak_opposing_nm[i] << " " << s.at_synchronism_nm[i] << "\n";
    data << "EOD\n";
    const std::string what = std::string(s.upshift ? "upshift" : "downshift") + ", " + fixed(s.oil_temp_c, 0) + " degC";
    const std::string colour = " lc rgb '" + temperature_colour(s.oil_temp_c) + "'";
    plot << (block ? ", " : "") << "$S" << block << " using 1:2 with linespoints pt " << (s.upshift ? 5 : 7) << " ps 0.5 lw 2"
         << (s.upshift ? " dt 2" : "") << colour << " title " << gnuplot_quote(what + ": peak")
         << ", $S" << block << " using 1:3 with linespoints pt " << (s.upshift ? 4 : 6) << " ps 0.5 lw 1"
         << (s.upshift ? " dt 2" : "") << colour << " title " << gnuplot_quote(what + ": at synchronism")
         // every point's values under the cursor (an SVG <title>)
         << ", " << hypertext_points("$S" + std::to_string(block) + " using 1:2:(sprintf('" + what + ", %.0f rpm: peak %.3g N m', $1, $2))",
                                     s.upshift ? 5 : 7, 0.5, temperature_colour(s.oil_temp_c))
         << ", " << hypertext_points("$S" + std::to_string(block) + " using 1:3:(sprintf('" + what + ", %.0f rpm: %.3g N m at synchronism', $1, $3))",
                                     s.upshift ? 4 : 6, 0.5, temperature_colour(s.oil_temp_c));
    ++block;
  }
  plot << std::setprecision(9) << ", " << chart.sync_limit_nm
       << " with lines lw 3 lc rgb '#c00000' title 'T_C,max with margin (sync_capacity, against the peak)'";
  if (std::abs(chart.indexing_limit_nm - chart.block_out_limit_nm) <= 1e-9 * std::abs(chart.block_out_limit_nm))
    plot << ", " << chart.block_out_limit_nm
         << " with lines lw 3 dt 4 lc rgb '#000000' title 'T_B,max = T_I,max with margin (block_out, indexing; against the drag at synchronism)'";
  else
    plot << ", " << chart.block_out_limit_nm
         << " with lines lw 3 dt 4 lc rgb '#000000' title 'T_B,max with margin (block_out, against the drag at synchronism)', "
         << chart.indexing_limit_nm << " with lines lw 2 dt 3 lc rgb '#555555' title 'T_I,max with margin (indexing, against the drag at synchronism)'";
  std::ostringstream s;
  s << data.str();
  const Canvas canvas{760, 520};
  for (const std::string ext : {"svg", "png"}) {
    s << begin_figure("map", ext, canvas) << "set grid\n" << kKeyBelow
      << title_command("Gear " + std::to_string(a.design.gear.number) + ": the drag each capacity checks, peak and at synchronism", canvas)
      << "set xlabel 'engine speed [rpm]'\nset ylabel 'torque [N m]'\nset yrange [0:*]\nset offsets 0, 0, graph 0.08, 0\n"
      << "plot " << plot.str() << "\n";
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
                      ": the drag opposing synchronisation over engine speed for every shift into the gear and every "
                      "mapped oil temperature (one colour scale for all gears): its peak along the synchronisation "
                      "(filled points), checked against the cone's synchronising capacity T_C,max (sync_capacity), and "
                      "its size at synchronism (open points), checked against the chamfers' T_B,max = T_I,max "
                      "(block_out, indexing), each limit with its margin. A peak line above T_C,max, or a line at "
                      "synchronism above T_B,max, violates that limit.",
      find(map, "map.svg"), find(map, "map.png"));
  const auto maps = dimensionless_figures(c, "", true);
  add("pi_c_map", "Gear " + std::to_string(c.gear.number) + ": cone design chart, Pi_C = n_c mu_C / sin(alpha) over cone angle for "
                      "cone friction 0.06-0.16; green is free of cone lock (cone_lock's limit, Pi_C = n_c (1 - lock margin) at the "
                      "static friction, n_c = " + std::to_string(c.cone.count) +
                      "); the design at its dynamic (filled) and static (open) friction, the box from blocking's low dynamic to "
                      "cone_lock's static friction.",
      find(maps, "pi_c_map.svg"), find(maps, "pi_c_map.png"));
  add("pi_i_map", "Gear " + std::to_string(c.gear.number) + ": chamfer design chart, Pi_I over chamfer angle for chamfer "
                      "friction 0-0.1 at the design's radius ratio; green blocks until synchronism (blocking's limit, "
                      "Pi_I = (1 - margin) Pi_C with both frictions at the low end of their scatter); the design at the low-end "
                      "chamfer friction blocking weighs (filled) and its nominal one (open), the box the chamfer friction's scatter.",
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
struct FixRow {
  int gear = 0;
  std::string freedom, changes, distance, time_ms, margin, apply, note;
};

struct Verdict {
  bool feasible = true;
  std::vector<std::string> lines;    ///< one per failing gear
  std::vector<FixRow> fixes;         ///< each failing gear's feasible fixes, nearest first
  std::vector<std::string> no_fix;   ///< a failing gear without one, and what the drag must give
};

Verdict verdict_of(const ReportInputs& in) {
  Verdict v;
  for (std::size_t i = 0; i < in.gears.size(); ++i) {
    const auto& a = in.gears[i];
    if (a.feasible) continue;
    v.feasible = false;
    std::ostringstream line;
    line << "Gear " << a.design.gear.number << " fails ";
    // Constraints failing by the same margin at the same point are said once ("block_out and indexing").
    std::vector<std::pair<std::string, std::string>> failing; // names, "(margin ..., worst at ...)"
    for (const auto& r : a.constraints) {
      if (r.satisfied()) continue;
      const std::string how = " (margin " + percent(r.margin) + (r.worst ? ", worst at " + worst_text(r) : "") + ")";
      auto same = std::find_if(failing.begin(), failing.end(), [&](const auto& f) { return f.second == how; });
      if (same != failing.end()) same->first += " and " + r.name;
      else failing.push_back({r.name, how});
    }
    bool first = true;
    for (const auto& [names, how] : failing) {
      line << (first ? "" : "; ") << names << how;
      first = false;
    }
    const auto& design = a.shifts.front().result;
    if (design.outcome != model::Outcome::Engaged) {
      line << (first ? "" : "; ") << "its design shift does not engage (" << model::name_of(design.outcome) << ")";
    } else if (!a.alignments.acceptable()) {
      line << (first ? "" : "; ") << "its design shift fails at too many tooth alignments (" << bands_text(a.alignments) << ")";
    }
    v.lines.push_back(line.str());
    const auto& fixes = i < in.fixes.size() ? in.fixes[i] : std::vector<design::DesignFix>{};
    const int gear = a.design.gear.number;
    bool any = false;
    for (const auto& f : fixes) {
      if (!f.feasible) continue;
      const cases::KeyAddress at = in.set ? in.set->address_of(gear) : cases::KeyAddress{gear, false, "", 0};
      FixRow row;
      row.gear = gear;
      row.freedom = fix_freedom(f);
      row.changes = fix_changes_text(f);
      row.distance = fixed(f.distance, 3);
      row.time_ms = f.recheck.engagement_time_s ? fixed(*f.recheck.engagement_time_s * 1e3, 1) : "-";
      row.margin = fix_margin_text(f);
      row.apply = case_apply_line(in.set ? in.set->source : "CASE", set_line(f, at));
      row.note = shared_note(f, at);
      v.fixes.push_back(row);
      any = true;
    }
    std::string rest = any ? "" : no_fix_text(a);
    for (const std::string& line : relief_lines(design::drag_relief(a))) rest += (rest.empty() ? "" : "; ") + line;
    if (!rest.empty()) v.no_fix.push_back("Gear " + std::to_string(gear) + ": " + rest);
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
      c.min_rpm = std::min(c.min_rpm, p.engine_rad_s * model::kRpmPerRadS);
      c.max_rpm = std::max(c.max_rpm, p.engine_rad_s * model::kRpmPerRadS);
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

// case_to_text's lines with each key under its section ("cone.count", not "count"), so a
// difference names the key as --set and the case file do.
std::vector<std::string> qualified_lines(const std::string& text) {
  std::vector<std::string> out;
  std::string section;
  for (const std::string& line : lines_of(text)) {
    if (!line.empty() && line.front() == '[') {
      section = line.substr(1, line.find(']') - 1);
      continue;
    }
    const std::size_t start = line.find_first_not_of(' ');
    if (start == std::string::npos) continue;
    const std::size_t end = line.find(' ', start);
    const std::string key = (section.empty() ? "" : section + ".") + line.substr(start, end - start);
    const std::size_t rest = end == std::string::npos ? line.size() : line.find_first_not_of(' ', end);
    std::string padded = "  " + key;
    padded.resize(std::max<std::size_t>(padded.size() + 2, 44), ' ');
    out.push_back(padded + (rest == std::string::npos ? "" : line.substr(rest)));
  }
  return out;
}

// The theory manual's file, read to be copied beside the report ("" when it cannot be read).
// A manual's text as the report's copy of it: its links to the other copied manuals name the
// copies (theory_drag.md), so they resolve inside the report's folder.
std::string manual_text(const std::string& name) {
  std::ifstream in(std::filesystem::path(docs_dir()) / name, std::ios::binary);
  std::ostringstream read;
  read << in.rdbuf();
  if (!in) return std::string();
  std::string text = read.str();
  for (const char* other : {"model.md", "drag.md", "decisions.md"}) {
    const std::string from = std::string("](") + other, to = std::string("](theory_") + other;
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) text.replace(at, from.size(), to);
  }
  return text;
}



} // namespace

std::string bands_text(const constraints::AlignmentCoverage& c) {
  std::ostringstream os;
  const double pitch = c.bands.pitch_rad;
  if (c.bands.bands.empty()) {
    os << "failing alignments: none found (scan of " << c.bands.scanned << ", resolution " << fixed(100.0 / std::max(c.bands.scanned, 1), 2)
       << " % of the pitch)";
    return os.str();
  }
  os << "failing alignments: " << fixed(c.bands.failing_fraction() * 100, 2) << " % of the pitch (allowed "
     << rounded(c.allowed_failing_fraction * 100) << " %";
  os << (c.acceptable() ? ", accepted): " : ", exceeded): ");
  bool first = true;
  for (const constraints::AlignmentBand& b : c.bands.bands) {
    os << (first ? "" : "; ") << model::name_of(b.outcome) << " at psi_0 " << fixed(b.from_rad, 5) << " to " << fixed(b.to_rad, 5) << " rad ("
       << fixed(b.width_rad() / pitch * 100, 2) << " %)";
    first = false;
  }
  return os.str();
}

GearReport gear_report(const ReportInputs& in) {
  const cases::CaseSet& set = *in.set;
  const Verdict verdict = verdict_of(in);
  const Coverage coverage = coverage_of(in);
  const Provenance& p = in.provenance;
  GearReport out;
  Document doc;
  doc.title = "syncopt feasibility report: " + (set.name.empty() ? set.source : set.name);
  doc.style = std::string(report_stylesheet());

  // Title and verdict banner.
  Section banner;
  banner.id = "verdict";
  banner.css = std::string("banner ") + (verdict.feasible ? "pass" : "fail");
  banner.level = 1;
  banner.title = {plain("Synchroniser feasibility report")};
  banner.blocks.push_back(paragraph({plain("Case "), code(set.source), plain(set.name.empty() ? "" : ": " + set.name)}));
  banner.blocks.push_back(paragraph({bold(std::string("Verdict: ") + (verdict.feasible ? "every gear is feasible" : "INFEASIBLE"))}, "verdict"));
  if (!verdict.feasible) {
    std::vector<Spans> failures, rest;
    for (const auto& l : verdict.lines) failures.push_back({plain(l)});
    banner.blocks.push_back(bullets(std::move(failures), "failures"));
    if (!verdict.fixes.empty()) {
      // The nearest feasible designs, one a row: what changes, how far, what it gives, and the
      // command that writes it into the case.
      banner.blocks.push_back(paragraph({bold("Fix:"), plain(" the nearest feasible designs (distance in the design variables scaled by their bounds)")}));
      std::vector<std::vector<Cell>> rows;
      for (const FixRow& f : verdict.fixes)
        rows.push_back({number_cell(std::to_string(f.gear)), text_cell(f.freedom), text_cell(f.changes + (f.note.empty() ? "" : " (" + f.note + ")")),
                        number_cell(f.distance), number_cell(f.time_ms), text_cell(f.margin), text_cell(Spans{code(f.apply)})});
      banner.blocks.push_back(table({number_cell("gear"), text_cell("free"), text_cell("change"), number_cell("distance"), number_cell("engages [ms]"),
                                     text_cell("nearest limit"), text_cell("write it into the case")},
                                    std::move(rows)));
    }
    for (const auto& l : verdict.no_fix) rest.push_back({plain(l)});
    if (!rest.empty()) banner.blocks.push_back(bullets(std::move(rest), "fixes"));
    // Where no geometry carries the drag: the drag model's own knobs (check's table, the same rows).
    for (std::size_t i = 0; i < in.knobs.size() && i < in.gears.size(); ++i) {
      const design::KnobTable& t = in.knobs[i];
      if (t.rows.empty()) continue;
      banner.blocks.push_back(paragraph({bold("Gear " + std::to_string(in.gears[i].design.gear.number) + ", the drag model's knobs"),
                                         plain(" at " + t.at.at.what + ", " + fixed(t.at.at.engine_speed_rpm, 0) + " rpm, " + fixed(t.at.at.oil_temp_c, 0) +
                                               " degC (" + t.at.constraint + " needs " + fixed(t.at.reduction_nm(), 1) + " N m less drag)")}));
      std::vector<std::vector<Cell>> rows;
      for (const design::KnobEffect& e : t.rows)
        rows.push_back({text_cell(e.what), text_cell(e.changes.size() <= 3 ? knob_changes_text(e) : "each step above"), number_cell(fixed(std::abs(e.removed_nm()) < 0.05 ? 0.0 : e.removed_nm(), 1)),
                        text_cell(knob_verdict_text(e)),
                        text_cell(e.passes ? Spans{code(case_apply_line(set.source, knob_set_words(e)))} : Spans{plain("")})});
      banner.blocks.push_back(table({text_cell("knob"), text_cell("change"), number_cell("drag removed [N m]"), text_cell("then"), text_cell("write it into the case")},
                                    std::move(rows)));
    }
  }
  {
    // What each gear's verdict covers (the same words as check's text and check.json's "scope").
    std::vector<Spans> scopes;
    for (const auto& a : in.gears)
      scopes.push_back({plain("Gear " + std::to_string(a.design.gear.number) + (a.feasible ? " feasible" : " INFEASIBLE") + " over: " +
                              constraints::scope_text(a))});
    banner.blocks.push_back(paragraph({bold("Scope:")}));
    banner.blocks.push_back(bullets(std::move(scopes), "scope"));
  }
  if (in.transmission)
    banner.blocks.push_back(paragraph({bold(std::string("The transmission over the drive cycle: ") + (in.transmission->feasible ? "every side feasible" : "INFEASIBLE")),
                                       plain(" (cycle-weighted mean " + fixed(in.transmission->mean_time_s * 1e3, 1) + " ms; the next page)")}));
  doc.sections.push_back(std::move(banner));
  int next_figure = 1;
  if (in.transmission) {
    const std::string svg_name = "fig01_transmission.svg";
    doc.sections.push_back(transmission_section(*in.transmission, next_figure++, svg_name));
    out.figures.push_back({svg_name, transmission_schematic_svg(*in.transmission)});
  }

  // What was checked.
  Section checked;
  checked.id = "coverage";
  checked.title = {plain("What was checked")};
  checked.page_break = false;
  checked.blocks.push_back(paragraph({plain("Drag maps cover oil at " + join_temps(coverage.temps_c) + " and engine speeds " +
                                            fixed(coverage.min_rpm, 0) + "-" + fixed(coverage.max_rpm, 0) + " rpm, every shift into each gear (" +
                                            std::to_string(coverage.points) + " points" +
                                            (coverage.invalid ? ", " + std::to_string(coverage.invalid) + " without an idle equilibrium" : "") + ").")}));
  if (!coverage.cold_checked)
    checked.blocks.push_back(paragraph({bold("Warning:"), plain(" Cold oil was not checked: no drag map at or below " + rounded(kColdOilC) +
                                                                " degC. Cold-start drag is several times the warm drag and decides block-out and "
                                                                "synchronising capacity; run "),
                                        code("syncopt check --oil-temp 40,-20"), plain(" (or "), code("whatif --oil-temp -20"), plain(").")},
                                       "warning", "cold-warning"));
  checked.blocks.push_back(paragraph({plain("Margins are (limit - value) / limit: positive is satisfied, the number says how much room is left. "
                                            "Green: more than 10 % left; amber, marked (tight): within 10 %; red, marked \u2717 violated: violated.")}));
  doc.sections.push_back(std::move(checked));

  // Provenance.
  Section provenance;
  provenance.id = "provenance";
  provenance.title = {plain("Provenance")};
  provenance.page_break = false;
  provenance.blocks.push_back(definitions({{text_cell("syncopt"), text_cell(p.version + ", commit " + p.git_commit)},
                                           {text_cell("command line"), text_cell({code(p.command_line)})},
                                           {text_cell("date (UTC)"), text_cell(p.date_utc)},
                                           {text_cell("case SHA-256"), text_cell({code(p.case_sha256)})},
                                           {text_cell("model"), text_cell({link("theory_model.md", "theory_model.md"), plain(" and "),
                                                                           link("theory_drag.md", "theory_drag.md"),
                                                                           plain(": syncopt's theory manual (sections and equations (M1)..., (D1)... cited "
                                                                                 "there), copied beside this report from the syncopt that wrote it")})}},
                                          "prov"));
  doc.sections.push_back(std::move(provenance));

  // Summary: gears x constraints.
  Section summary;
  summary.id = "summary";
  summary.title = {plain("Summary")};
  summary.page_break = false;
  // One column per distinct constraint: a column equal to an earlier one on every gear joins it
  // ("block_out = indexing"); a column tight on every gear is not toned amber (a margin every
  // gear shares tells nothing about one of them) and is said once below the table.
  // With one gear, "every gear" says nothing: its columns stay as they are.
  // The columns: the registry's constraints that judge any gear (a lined gear has the lining's
  // too), a gear not judged by one showing "-" there.
  std::vector<std::string> names;
  for (const constraints::ConstraintSpec& spec : constraints::registry())
    if (std::any_of(in.gears.begin(), in.gears.end(), [&](const constraints::GearAssessment& a) { return spec.applies(a.design); }))
      names.emplace_back(spec.name);
  auto result_of = [](const constraints::GearAssessment& a, const std::string& name) -> const constraints::ConstraintResult* {
    auto it = std::find_if(a.constraints.begin(), a.constraints.end(), [&](const constraints::ConstraintResult& r) { return r.name == name; });
    return it == a.constraints.end() ? nullptr : &*it;
  };
  const std::size_t n_constraints = names.size();
  const bool several_gears = in.gears.size() >= 2;
  std::vector<int> same_as(n_constraints, -1);
  std::vector<bool> tight_everywhere(n_constraints, several_gears);
  for (std::size_t j = 0; j < n_constraints && several_gears; ++j) {
    for (const auto& a : in.gears) {
      const constraints::ConstraintResult* r = result_of(a, names[j]);
      if (!r || !(r->margin >= 0 && r->margin < 0.10)) tight_everywhere[j] = false;
    }
    for (std::size_t k = 0; k < j && same_as[j] < 0; ++k)
      if (same_as[k] < 0 && std::all_of(in.gears.begin(), in.gears.end(), [&](const constraints::GearAssessment& a) {
            const constraints::ConstraintResult *rj = result_of(a, names[j]), *rk = result_of(a, names[k]);
            return rj && rk && std::abs(rj->margin - rk->margin) <= 1e-9 * (1 + std::abs(rk->margin));
          }))
        same_as[j] = static_cast<int>(k);
  }
  std::vector<std::string> column_names(n_constraints);
  for (std::size_t j = 0; j < n_constraints; ++j) column_names[j] = names[j];
  for (std::size_t j = 0; j < n_constraints; ++j)
    if (same_as[j] >= 0) column_names[static_cast<std::size_t>(same_as[j])] += " = " + names[j];
  std::vector<Cell> header = {number_cell("gear"), number_cell("verdict"), number_cell("engagement [ms]")};
  for (std::size_t j = 0; j < n_constraints; ++j)
    if (same_as[j] < 0) header.push_back(number_cell(column_names[j]));
  std::vector<std::vector<Cell>> rows;
  for (const auto& a : in.gears) {
    const std::string t = a.engagement_time_s ? fixed(*a.engagement_time_s * 1e3, 1)
                                                            : model::name_of(a.shifts.front().result.outcome);
    std::vector<Cell> row = {Cell{{link(std::to_string(a.design.gear.number), "#gear-" + std::to_string(a.design.gear.number))}, false, {}},
                             number_cell(a.feasible ? "feasible" : "\u2717 infeasible", a.feasible ? Tone::Ok : Tone::Bad), number_cell(t)};
    for (std::size_t j = 0; j < n_constraints; ++j) {
      if (same_as[j] >= 0) continue;
      const constraints::ConstraintResult* r = result_of(a, names[j]);
      if (!r) {
        row.push_back(number_cell("-"));
        continue;
      }
      const double m = r->margin;
      row.push_back(tight_everywhere[j] ? number_cell(percent(m)) : number_cell(percent(m) + margin_mark(m), margin_tone(m)));
    }
    rows.push_back(std::move(row));
  }
  summary.blocks.push_back(table(std::move(header), std::move(rows)));
  for (std::size_t j = 0; j < n_constraints; ++j) {
    if (same_as[j] >= 0) {
      summary.blocks.push_back(paragraph({code(names[j]), plain(" has the margins of "), code(names[static_cast<std::size_t>(same_as[j])]),
                                          plain(" on every gear (the same limit and the same worst point): one column.")}));
    } else if (tight_everywhere[j]) {
      double low = 1, high = 0;
      for (const auto& a : in.gears) {
        low = std::min(low, result_of(a, names[j])->margin); // tight everywhere: every gear has it
        high = std::max(high, result_of(a, names[j])->margin);
      }
      summary.blocks.push_back(paragraph({code(column_names[j]), plain(" is within 10 % on every gear (" + percent(low) +
                                                                      (high > low + 5e-4 ? " to " + percent(high) : "") +
                                                                      "), so it is not marked amber here; each gear's table marks it.")}));
    }
  }
  // A one-gear report has its summary on the verdict's page, before the contents.
  const bool summary_first = in.gears.size() == 1 && !in.transmission;
  if (summary_first) doc.sections.insert(doc.sections.begin() + 1, std::move(summary));
  else doc.sections.push_back(std::move(summary));

  for (std::size_t gi = 0; gi < in.gears.size(); ++gi) {
    const auto& a = in.gears[gi];
    const model::Case& c = a.design;
    const auto& shift = a.shifts.front();
    Section gear;
    gear.id = "gear-" + std::to_string(c.gear.number);
    gear.css = "gear";
    gear.title = {plain("Gear " + std::to_string(c.gear.number) + (a.feasible ? "" : " \u2717 infeasible"))};
    std::ostringstream design;
    design << "Design: cone " << rounded(c.cone.angle_rad * model::kDegPerRad) << " deg, mean diameter " << rounded(2e3 * c.cone.mean_radius_m)
           << " mm, " << c.cone.count << " cone(s); chamfer " << rounded(c.chamfer.angle_rad * model::kDegPerRad) << " deg, pitch diameter "
           << rounded(2e3 * c.chamfer.pitch_radius_m) << " mm. Simulated: " << shift.what << " at " << fixed(shift.engine_speed_rpm, 0)
           << " rpm, " << fixed(shift.oil_temp_c, 0) << " degC: " << model::name_of(shift.result.outcome)
           << (shift.result.total_time_s ? " in " + fixed(*shift.result.total_time_s * 1e3, 1) + " ms" : "") << ".";
    gear.blocks.push_back(paragraph({plain(design.str())}));
    std::vector<std::vector<Cell>> constraint_rows;
    for (const auto& r : a.constraints) {
      const ShownRow shown = shown_row(r);
      constraint_rows.push_back({text_cell(r.name), number_cell(percent(r.margin) + margin_mark(r.margin), margin_tone(r.margin)),
                                 number_cell(rounded(shown.value)), number_cell(rounded(shown.limit)), text_cell(shown.unit), text_cell(worst_text(r)),
                                 text_cell(shown.detail)});
    }
    gear.blocks.push_back(table({text_cell("constraint"), number_cell("margin"), number_cell("value"), number_cell("limit"), text_cell("unit"),
                                 text_cell("worst point"), text_cell("detail")},
                                std::move(constraint_rows)));
    for (const ReportFigure& f : gear_figures(a, next_figure)) {
      const std::string svg_name = figure_file(f, "svg"), png_name = figure_file(f, "png");
      gear.blocks.push_back(figure(f.number, f.svg, svg_name, {plain(f.caption + " Files: " + svg_name + ", " + png_name + ".")}));
      // The five-panel scope needs a page of its own in print; the others share one two by two.
      if (f.slug.size() > 11 && f.slug.compare(f.slug.size() - 11, 11, "_engagement") == 0) gear.blocks.back().css = "tall";
      out.figures.push_back({svg_name, f.svg});
      if (!f.png.empty()) out.figures.push_back({png_name, f.png});
    }
    if (gi < in.windows.size()) {
      const design::DesignWindow& w = in.windows[gi];
      const auto files = window_figures(w);
      const Figure* svg = find(files, "window_gear" + std::to_string(w.gear) + ".svg");
      const Figure* png = find(files, "window_gear" + std::to_string(w.gear) + ".png");
      if (svg) {
        const ReportFigure f{next_figure++, "gear" + std::to_string(w.gear) + "_window", window_caption(w), svg->content, png ? png->content : ""};
        const std::string svg_name = figure_file(f, "svg"), png_name = figure_file(f, "png");
        gear.blocks.push_back(figure(f.number, f.svg, svg_name, {plain(f.caption + " Files: " + svg_name + ", " + png_name + ".")}));
        out.figures.push_back({svg_name, f.svg});
        if (!f.png.empty()) out.figures.push_back({png_name, f.png});
      }
    }
    if (gi < in.sensitivities.size()) {
      const design::GearSensitivity& g = in.sensitivities[gi];
      gear.blocks.push_back(heading({plain("Sensitivities")}));
      gear.blocks.push_back(paragraph({plain("Of the design shift's mean engagement time over " + std::to_string(a.alignments.pitch_samples) +
                                             " tooth alignments of the pitch (" + fixed(g.objective_s * 1e3, 2) +
                                             " ms), ranked by |elasticity| = (dt/t)/(dp/p) (central differences; margins of closed-form "
                                             "constraints analytic). The oil temperature's elasticity is against kelvin, which ranks "
                                             "it high; its d t / d p is per degC.")}));
      std::vector<std::vector<Cell>> sensitivity_rows;
      for (const design::ParameterSensitivity& s : g.parameters) {
        const design::MarginDerivative* most = design::most_affected(s);
        std::ostringstream d, margin;
        d << std::scientific << std::setprecision(3) << s.d_objective * 1e3;
        if (most) margin << most->constraint << " (" << std::scientific << std::setprecision(2) << most->derivative << ")";
        sensitivity_rows.push_back({text_cell(s.key), number_cell(rounded(s.value, 6)), text_cell(s.unit), number_cell(d.str()),
                                    number_cell(fixed(s.elasticity, 3)), text_cell(margin.str())});
      }
      gear.blocks.push_back(table({text_cell("parameter"), number_cell("value"), text_cell("unit"), number_cell("d t / d p [ms per unit]"),
                                   number_cell("elasticity"), text_cell("margin most affected [per unit]")},
                                  std::move(sensitivity_rows)));
    }
    doc.sections.push_back(std::move(gear));
  }

  // Appendix: the inputs with units, and what the case assumes.
  // The checked gears' inputs only: the default gear's in full where it was checked (else the
  // first checked gear's), the others where they differ; a gear not checked is left out.
  std::vector<int> checked_gears;
  for (const auto& a : in.gears) checked_gears.push_back(a.design.gear.number);
  const bool default_checked = std::find(checked_gears.begin(), checked_gears.end(), set.default_gear) != checked_gears.end();
  const model::Case& reference = set.gear(default_checked || checked_gears.empty() ? set.default_gear : checked_gears.front());
  const std::vector<std::string> reference_lines = lines_of(cases::case_to_text(reference));
  std::string left_out;
  for (const model::Case& c : set.gears)
    if (!checked_gears.empty() && std::find(checked_gears.begin(), checked_gears.end(), c.gear.number) == checked_gears.end())
      left_out += (left_out.empty() ? "" : ", ") + std::to_string(c.gear.number);
  Section inputs;
  inputs.id = "inputs";
  inputs.title = {plain("Inputs")};
  inputs.blocks.push_back(paragraph({plain("The resolved case of gear " + std::to_string(reference.gear.number) +
                                           (default_checked ? " (the default gear)" : " (the first gear checked)") + ", every value with its unit" +
                                           (checked_gears.size() > 1 ? "; the other checked gears list only what differs, each key under its section" : "") +
                                           (left_out.empty() ? "." : ". Gears " + left_out + " were not checked: their inputs are left out (`syncopt case check` prints them)."))}));
  inputs.blocks.push_back(code_block(reference_lines));
  const std::vector<std::string> reference_keys = qualified_lines(cases::case_to_text(reference));
  for (const model::Case& c : set.gears) {
    if (c.gear.number == reference.gear.number) continue;
    if (!checked_gears.empty() && std::find(checked_gears.begin(), checked_gears.end(), c.gear.number) == checked_gears.end()) continue;
    std::vector<std::string> differs;
    for (const auto& l : qualified_lines(cases::case_to_text(c)))
      if (std::find(reference_keys.begin(), reference_keys.end(), l) == reference_keys.end()) differs.push_back(l);
    inputs.blocks.push_back(heading({plain("Gear " + std::to_string(c.gear.number) + ", where it differs")}));
    inputs.blocks.push_back(code_block(std::move(differs)));
  }
  inputs.blocks.push_back(heading({plain("Values the case marks as assumed")}, "assumed"));
  if (in.assumed.empty()) {
    inputs.blocks.push_back(paragraph({plain("None are marked (or the case file could not be read again).")}));
  } else {
    std::vector<std::vector<Cell>> assumed_rows;
    for (const auto& v : in.assumed)
      assumed_rows.push_back({text_cell({code(v.key)}), text_cell(v.value), text_cell(v.reason), number_cell(std::to_string(v.line))});
    inputs.blocks.push_back(table({text_cell("key"), text_cell("value"), text_cell("reason, as the case gives it"), number_cell("line")},
                                  std::move(assumed_rows)));
  }
  doc.sections.push_back(std::move(inputs));

  // Contents, after the banner: every section, each gear with its verdict.
  Section contents;
  contents.id = "contents";
  contents.title = {plain("Contents")};
  contents.page_break = false;
  std::vector<Spans> entries;
  for (const Section& s : doc.sections) {
    if (s.level == 1 || s.id.empty()) continue;
    std::string title;
    for (const Span& span : s.title) title += span.text;
    entries.push_back({link(title, "#" + s.id)});
  }
  entries.push_back({link("Theory manual: model", "theory_model.md"), plain(", "), link("drag", "theory_drag.md"), plain(", "),
                     link("decisions", "theory_decisions.md")});
  contents.blocks.push_back(bullets(std::move(entries), "toc"));
  doc.sections.insert(doc.sections.begin() + (summary_first ? 2 : 1), std::move(contents));
  for (const char* name : {"model.md", "drag.md", "decisions.md"})
    if (const std::string text = manual_text(name); !text.empty()) out.figures.push_back({std::string("theory_") + name, text});

  out.markdown = to_markdown(doc);
  out.html = to_html(doc);
  return out;
}

GearReport feasibility_report(const cases::CaseSet& set, const commands::CheckResult& checked, const commands::FeasibilityEvidence& evidence,
                              const commands::TransmissionCheckResult* transmission) {
  ReportInputs inputs;
  inputs.transmission = transmission;
  inputs.set = &set;
  inputs.gears = checked.assessments();
  inputs.fixes = checked.all_fixes();
  for (const commands::CheckedGear& g : checked.gears) inputs.knobs.push_back(g.knobs);
  inputs.sensitivities = evidence.sensitivities;
  inputs.windows = evidence.windows;
  inputs.assumed = evidence.assumed;
  inputs.provenance = provenance_of(set);
  return gear_report(inputs);
}

} // namespace syncopt::report
