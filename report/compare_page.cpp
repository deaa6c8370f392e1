#include "syncopt/report/compare_page.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "syncopt/model/drag_torque.hpp"
#include "syncopt/model/engagement.hpp"
#include "syncopt/report/document.hpp"
#include "syncopt/report/engagement_report.hpp"
#include "syncopt/report/gear_report.hpp"
#include "syncopt/report/window_figure.hpp"

namespace syncopt::report {
namespace {

std::string digits(double v, int decimals) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(decimals) << v;
  return os.str();
}

// Margins as the report prints them: points of percent, one decimal.
std::string points(double margin) { return digits(margin * 100, 1); }

std::string shown(const nlohmann::json& v) { return v.is_null() ? "-" : v.is_string() ? v.get<std::string>() : v.dump(); }

std::string time_ms(const std::optional<double>& t) { return t ? digits(*t * 1e3, 1) : "-"; }

// The design shift with its trace, as the report's scope figure draws it.
model::EngagementResult traced_shift(const model::Case& c) {
  const auto drag = model::make_shift_drag(c);
  model::SimulationOptions traced;
  traced.record_trace = true;
  return model::EngagementSimulator(c, *drag, traced).simulate();
}

// A trace as a gnuplot datablock: t [ms], x [mm], slip [rpm], P1 [MPa], cone torque toward sync [N m].
std::string trace_block(const std::string& name, const model::EngagementResult& r) {
  std::ostringstream os;
  os << std::setprecision(9) << "$" << name << " << EOD\n";
  const double toward = toward_synchronism(r);
  for (const auto& s : r.trace)
    os << s.t_s * 1e3 << " " << s.x_m * 1e3 << " " << s.slip_rad_s * model::kRpmPerRadS << " " << s.p1_pa * 1e-6 << " "
       << toward * s.cone_torque_nm << "\n";
  if (r.trace.empty()) os << "NaN NaN NaN NaN NaN\n";
  os << "EOD\n";
  return os.str();
}

// The two design shifts on one time axis: four panels, A solid, B dashed, one colour a quantity.
std::vector<Figure> scope_figure(const commands::ComparedGear& g, const std::string& stem) {
  const model::EngagementResult a = traced_shift(g.a.design), b = traced_shift(g.b.design);
  const double end_ms = std::max(a.end_time_s, b.end_time_s) * 1e3 * 1.02;
  struct Panel {
    std::string ylabel, column, colour;
  };
  const std::vector<Panel> panels = {{"sleeve position [mm]", "2", "#1f77b4"},
                                     {"slip [rpm]", "3", "#d62728"},
                                     {"apply pressure P1 [MPa]", "4", "#ff7f0e"},
                                     {"cone torque T_C [N m]", "5", "#2ca02c"}};
  const Canvas canvas{1000, 900};
  const double left = 0.10, right = 0.97, top = 0.90, bottom = 0.10;
  const double height = (top - bottom) / panels.size();
  std::string script = trace_block("A", a) + trace_block("B", b);
  for (const std::string ext : {"svg", "png"}) {
    script += begin_figure(stem, ext, canvas);
    script += "set multiplot\nset grid\nset xrange [0:" + digits(end_ms, 4) + "]\n";
    script += "set lmargin at screen " + digits(left, 3) + "\nset rmargin at screen " + digits(right, 3) + "\n";
    script += "set label 101 " + gnuplot_quote("Gear " + std::to_string(g.gear) + ": the design shifts of A (solid, " + time_ms(g.a.engagement_time_s) +
                                               " ms) and B (dashed, " + time_ms(g.b.engagement_time_s) + " ms)") +
              " at screen 0.5, screen 0.96 center font ',13'\n";
    for (std::size_t k = 0; k < panels.size(); ++k) {
      const double t = top - height * k, bottom_k = t - height;
      script += "set tmargin at screen " + digits(t, 3) + "\nset bmargin at screen " + digits(bottom_k + 0.012, 3) + "\n";
      script += "set ylabel " + gnuplot_quote(panels[k].ylabel) + "\n";
      script += k + 1 == panels.size() ? "set xlabel 'time [ms]'\nset format x '%g'\n" : "unset xlabel\nset format x ''\n";
      script += k == 0 ? "set key inside right bottom font ',10'\n" : "set key off\n";
      script += "plot $A using 1:" + panels[k].column + " with lines lw 2 lc rgb '" + panels[k].colour + "' title 'A', $B using 1:" + panels[k].column +
                " with lines lw 2 dt 2 lc rgb '#000000' title 'B'\n";
      script += "unset label 101\n";
    }
    script += "unset multiplot\n";
  }
  return run_gnuplot(script, "unused.dat", "", {stem + ".svg", stem + ".png"});
}

// Both drag maps over engine speed: each series' peak opposing drag, A solid and B dashed, with
// each side's T_C,max (the limit the peak is checked against).
std::vector<Figure> drag_figure(const commands::ComparedGear& g, const std::string& stem) {
  std::ostringstream data, plot;
  data << std::setprecision(9);
  int block = 0;
  for (const auto& [name, side] : {std::pair<std::string, const constraints::GearAssessment*>{"A", &g.a}, {"B", &g.b}}) {
    const DragChart chart = drag_chart(*side);
    for (const DragChart::Series& s : chart.series) {
      data << "$D" << block << " << EOD\n";
      for (std::size_t i = 0; i < s.engine_rpm.size(); ++i) data << s.engine_rpm[i] << " " << s.peak_opposing_nm[i] << "\n";
      data << "EOD\n";
      plot << (block ? ", " : "") << "$D" << block << " using 1:2 with linespoints pt " << (s.upshift ? 5 : 7) << " ps 0.5 lw 2"
           << (name == "B" ? " dt 2" : "") << " lc rgb '" << (name == "A" ? "#1f77b4" : "#000000") << "' title "
           << gnuplot_quote(name + ": " + (s.upshift ? "upshift" : "downshift") + ", " + digits(s.oil_temp_c, 0) + " degC, peak")
           << ", " << hypertext_points("$D" + std::to_string(block) + " using 1:2:(sprintf('" + name + ", " + (s.upshift ? "upshift" : "downshift") + ", " +
                                           digits(s.oil_temp_c, 0) + " degC, %.0f rpm: peak %.3g N m', $1, $2))",
                                       s.upshift ? 5 : 7, 0.5, name == "A" ? "#1f77b4" : "#000000");
      ++block;
    }
    plot << (block ? ", " : "") << chart.sync_limit_nm << " with lines lw 3" << (name == "B" ? " dt 2" : "") << " lc rgb '#c00000' title "
         << gnuplot_quote(name + ": T_C,max with margin");
  }
  const Canvas canvas{760, 560};
  std::ostringstream s;
  s << data.str();
  for (const std::string ext : {"svg", "png"})
    s << begin_figure(stem, ext, canvas) << "set grid\n" << kKeyBelow
      << title_command("Gear " + std::to_string(g.gear) + ": the peak drag opposing synchronisation, A and B", canvas)
      << "set xlabel 'engine speed [rpm]'\nset ylabel 'torque [N m]'\nset yrange [0:*]\nplot " << plot.str() << "\n";
  return run_gnuplot(s.str(), "unused.dat", "", {stem + ".svg", stem + ".png"});
}

const Figure* named(const std::vector<Figure>& figures, const std::string& name) {
  for (const Figure& f : figures)
    if (f.name == name) return &f;
  return nullptr;
}

std::string verdict_word(const constraints::GearAssessment& a) { return a.feasible ? "feasible" : "INFEASIBLE"; }

} // namespace

ComparePage compare_page(const commands::CompareResult& r, const std::vector<design::DesignWindow>& windows) {
  ComparePage out;
  Document doc;
  doc.title = "syncopt: design comparison";
  doc.style = std::string(report_stylesheet());
  Section banner;
  banner.id = "verdict";
  banner.level = 1;
  bool both = true;
  for (const commands::ComparedGear& g : r.gears) both = both && g.a.feasible && g.b.feasible;
  banner.css = std::string("banner ") + (both ? "pass" : "fail");
  banner.title = {plain("Design comparison")};
  banner.blocks.push_back(definitions({{text_cell("A"), text_cell(Spans{code(r.a_source)})}, {text_cell("B"), text_cell(Spans{code(r.b_source)})}}));
  std::vector<std::vector<Cell>> rows;
  for (const commands::ComparedGear& g : r.gears) {
    std::string diff = "-";
    if (g.a.engagement_time_s && g.b.engagement_time_s) diff = digits((*g.b.engagement_time_s - *g.a.engagement_time_s) * 1e3, 1);
    rows.push_back({number_cell(std::to_string(g.gear)), number_cell(verdict_word(g.a), g.a.feasible ? Tone::Ok : Tone::Bad),
                    number_cell(verdict_word(g.b), g.b.feasible ? Tone::Ok : Tone::Bad), number_cell(time_ms(g.a.engagement_time_s)),
                    number_cell(time_ms(g.b.engagement_time_s)), number_cell(diff)});
  }
  banner.blocks.push_back(paragraph({bold("Verdicts"), plain(" over each side's own scope (the drag map at the run's temperatures):")}));
  banner.blocks.push_back(table({number_cell("gear"), number_cell("A"), number_cell("B"), number_cell("A engaged [ms]"), number_cell("B engaged [ms]"),
                                 number_cell("B - A [ms]")},
                                std::move(rows)));
  doc.sections.push_back(std::move(banner));

  int next = 1;
  for (std::size_t i = 0; i < r.gears.size(); ++i) {
    const commands::ComparedGear& g = r.gears[i];
    Section s;
    s.id = "gear-" + std::to_string(g.gear);
    s.css = "gear";
    s.title = {plain("Gear " + std::to_string(g.gear) + ": A " + verdict_word(g.a) + ", B " + verdict_word(g.b))};
    // Every margin in both, paired by name (a constraint only one side is judged by shows "-").
    std::vector<std::vector<Cell>> margins;
    auto find = [](const constraints::GearAssessment& a, const std::string& name) -> const constraints::ConstraintResult* {
      for (const constraints::ConstraintResult& c : a.constraints)
        if (c.name == name) return &c;
      return nullptr;
    };
    std::vector<std::string> names;
    for (const auto& c : g.a.constraints) names.push_back(c.name);
    for (const auto& c : g.b.constraints)
      if (!find(g.a, c.name)) names.push_back(c.name);
    for (const std::string& name : names) {
      const constraints::ConstraintResult *ra = find(g.a, name), *rb = find(g.b, name);
      margins.push_back({text_cell(name), ra ? number_cell(points(ra->margin), margin_tone(ra->margin)) : number_cell("-"),
                         rb ? number_cell(points(rb->margin), margin_tone(rb->margin)) : number_cell("-"),
                         ra && rb ? number_cell(points(rb->margin - ra->margin)) : number_cell("-")});
    }
    s.blocks.push_back(paragraph({bold("Margins"), plain(" (limit - value) / limit in %; the difference in points:")}));
    s.blocks.push_back(table({text_cell("constraint"), number_cell("A [%]"), number_cell("B [%]"), number_cell("B - A [points]")}, std::move(margins)));
    std::vector<std::vector<Cell>> inputs;
    for (const commands::KeyChange& c : g.changed) inputs.push_back({text_cell(Spans{code(c.key)}), number_cell(shown(c.a)), number_cell(shown(c.b))});
    if (inputs.empty()) s.blocks.push_back(paragraph({bold("Inputs:"), plain(" A and B are the same case for this gear.")}));
    else {
      s.blocks.push_back(paragraph({bold("Inputs that differ"), plain(" (in the case file's units):")}));
      s.blocks.push_back(table({text_cell("key"), number_cell("A"), number_cell("B")}, std::move(inputs)));
    }
    auto add = [&](const std::vector<Figure>& made, const std::string& stem, const std::string& slug, const std::string& caption) {
      const Figure* svg = named(made, stem + ".svg");
      if (!svg) return;
      std::ostringstream file;
      file << "fig" << std::setw(2) << std::setfill('0') << next << "_gear" << g.gear << "_" << slug;
      s.blocks.push_back(figure(next, svg->content, file.str() + ".svg", {plain(caption + " Files: " + file.str() + ".svg, " + file.str() + ".png.")}));
      out.figures.push_back({file.str() + ".svg", svg->content});
      if (const Figure* png = named(made, stem + ".png")) out.figures.push_back({file.str() + ".png", png->content});
      ++next;
    };
    add(scope_figure(g, "scope"), "scope", "engagement",
        "Gear " + std::to_string(g.gear) + ": the design shifts of A (solid) and B (dashed) on one time axis: sleeve position, slip, apply "
        "pressure and cone torque.");
    add(drag_figure(g, "drag"), "drag", "drag_map",
        "Gear " + std::to_string(g.gear) + ": the peak drag opposing synchronisation over engine speed for each shift and temperature "
        "of A (solid) and B (dashed), each against its own T_C,max with margin (sync_capacity).");
    if (i < windows.size()) {
      const design::DesignWindow& w = windows[i];
      const std::string stem = "window_gear" + std::to_string(w.gear);
      add(window_figures(w), stem, "window", window_caption(w));
    }
    doc.sections.push_back(std::move(s));
  }
  out.markdown = to_markdown(doc);
  out.html = to_html(doc);
  return out;
}

} // namespace syncopt::report
