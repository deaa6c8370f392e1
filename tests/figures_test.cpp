// Figures and the report tested as a person looks at them (issue 12): every series a legend names
// is drawn and its legend sample can be seen; the engagement figure has its panels, phases, title
// block and failure mark; the report has its verdict, coverage, provenance, numbered figures (also
// as files), print stylesheet and the values the case assumes.

#include <gtest/gtest.h>

#include "syncopt/constraints/closed_form.hpp"
#include "syncopt/report/dimensionless_maps.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "syncopt/cases/assumptions.hpp"
#include "syncopt/cases/case_loader.hpp"
#include "syncopt/tests/support/run_cli.hpp"
#include "syncopt/tests/support/svg_layout.hpp"
#include "syncopt/tests/support/svg_series.hpp"
#include "syncopt/report/engagement_report.hpp"
#include "syncopt/report/gnuplot.hpp"
#include "syncopt/report/gear_report.hpp"
#include "syncopt/constraints/names.hpp"
#include "syncopt/constraints/assessment.hpp"
#include "syncopt/model/oil.hpp"

namespace syncopt {
namespace {

namespace fs = std::filesystem;

std::string dct6() { return "--case '" + test::bundled_case("dct6.toml").string() + "' "; }

// Every titled series draws something, and its legend entry shows a line or a marker that can be
// seen on white; `min_segments` for the curves drawn as lines.
void expect_every_series_drawn(const fs::path& svg_file, int min_segments) {
  const auto series = test::svg_series(test::read_text(svg_file));
  int drawn = 0;
  for (const auto& s : series) {
    if (s.subpaths > 0 || s.points > 0) ++drawn;
    if (s.title.empty()) continue;
    const bool marker = s.points >= 2;             // the legend's marker and at least one on the plot
    const bool box = !s.key_sample && s.subpaths >= 2; // a box series: its legend box and the box
    EXPECT_TRUE(marker || box || (s.key_sample && s.visible_stroke)) << svg_file.filename() << ": legend of '" << s.title << "' shows nothing visible";
    if (s.key_sample) {
      EXPECT_GE(s.longest_subpath, min_segments) << svg_file.filename() << ": '" << s.title << "' is not drawn as a line";
    }
  }
  EXPECT_GT(drawn, 0) << svg_file.filename();
}

TEST(Figures, EveryFigureOfEveryCommandDrawsEachSeriesItsLegendNames) {
  const auto dir = test::scratch_dir("figures_all");
  struct Run {
    std::string args, out;
    int min_segments;
  };
  for (const Run& run : {Run{"simulate", "sim", 10}, Run{"maps --gear 2", "maps", 4}, Run{"dragmap --speeds 6 --oil-temp 40,-20", "drag", 4},
                         Run{"sweep --param cone.angle_deg --values 6.5,7.5", "sweep", 10}}) {
    const fs::path out = dir / run.out;
    const test::CliResult r = test::run_cli(dct6() + run.args + " --out '" + out.string() + "'", dir);
    ASSERT_LE(r.exit_code, 1) << run.args << r.err;
    int svgs = 0;
    for (const auto& entry : fs::directory_iterator(out))
      if (entry.path().extension() == ".svg") {
        ++svgs;
        expect_every_series_drawn(entry.path(), run.min_segments);
        EXPECT_TRUE(fs::exists(fs::path(entry.path()).replace_extension(".png"))) << entry.path();
      }
    EXPECT_GT(svgs, 0) << run.args;
  }
  // The sweep's legend speaks the schema's words and units, not the raw key.
  const std::string sweep = test::read_text(dir / "sweep" / "sleeve_displacement.svg");
  EXPECT_NE(sweep.find("<text>cone half angle alpha = 6.5 deg</text>"), std::string::npos);
  fs::remove_all(dir);
}

// Issue 40 item 4: every plotted point readable without a ruler. gnuplot's hypertext (which
// wants its mouse script) becomes plain SVG <title>s; the report's drag map carries one for each
// point, peak and at synchronism, and the window one for each marker; no script is referenced.
TEST(Figures, EveryPlottedPointCarriesItsValuesAsATitle) {
  EXPECT_EQ(report::hypertext_as_titles("<g onmousemove=\"gnuplot_svg.showHypertext(evt,'1000 rpm: peak 0.4 N m')\" "
                                        "onmouseout=\"gnuplot_svg.hideHypertext()\"><title> </title><use/></g>"),
            "<g><title>1000 rpm: peak 0.4 N m</title><use/></g>");
  const auto dir = test::scratch_dir("figure_titles");
  const fs::path out = dir / "r";
  const test::CliResult r = test::run_cli(dct6() + "check --gear 4 --out '" + out.string() + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string map = test::read_text(out / "fig01_gear4_drag_map.svg");
  const nlohmann::json check = nlohmann::json::parse(test::read_text(out / "check.json"));
  std::size_t peaks = 0, at_sync = 0;
  for (std::size_t at = 0; (at = map.find("rpm: peak ", at)) != std::string::npos; ++at) ++peaks;
  for (std::size_t at = 0; (at = map.find(" N m at synchronism</title>", at)) != std::string::npos; ++at) ++at_sync;
  EXPECT_GT(peaks, 0u);
  EXPECT_EQ(peaks, at_sync) << "a title for each point's peak and its drag at synchronism";
  EXPECT_NE(map.find("<title>downshift, 40 degC, 1000 rpm: peak "), std::string::npos);
  const std::string window = test::read_text(out / "fig05_gear4_window.svg");
  EXPECT_NE(window.find("<title>case design, 118.8 ms: cone angle 7.00 deg, chamfer angle 60.00 deg</title>"), std::string::npos);
  for (const auto& entry : fs::directory_iterator(out))
    if (entry.path().extension() == ".svg") {
      EXPECT_EQ(test::read_text(entry.path()).find("gnuplot_svg"), std::string::npos) << entry.path();
    }
  EXPECT_EQ(test::read_text(out / "report.html").find("gnuplot_svg"), std::string::npos);
}

TEST(Figures, EngagementFigureIsAScopeWithPhasesTitleBlockAndItsFailureMarked) {
  const auto dir = test::scratch_dir("figures_engagement");
  const test::CliResult ok = test::run_cli(dct6() + "simulate --out '" + (dir / "ok").string() + "'", dir);
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  const std::string svg = test::read_text(dir / "ok" / "engagement.svg");
  const auto series = test::svg_series(svg);
  for (const char* title : {"x sleeve", "target gear", "sleeve (output shaft)", "P1 (apply)", "P2 (vented)", "P_IN (supply)",
                            "F_H = (P1-P2) A_S", "cone T_C", "chamfer T_I", "drag -T_D (opposes)"}) {
    const test::SvgSeries* s = test::series_titled(series, title);
    ASSERT_NE(s, nullptr) << title;
    EXPECT_TRUE(s->visible_stroke && s->key_sample) << title;
    EXPECT_GE(s->longest_subpath, 99) << title << ": one continuous line over the engagement";
  }
  for (const char* phase : {">pressure build-up<", ">free travel 1<", ">synchronisation<", ">unblocking<", ">free travel 2<",
                            ">indexing<", ">final travel<"})
    EXPECT_NE(svg.find(phase), std::string::npos) << phase;
  EXPECT_NE(svg.find(">Gear 4, 5-4 downshift, engine 2000 rpm, oil 40 degC"), std::string::npos);
  { // the title's time is the same run's, from its summary.json (not a number copied from an earlier run)
    const double total_ms = nlohmann::json::parse(test::read_text(dir / "ok" / "summary.json")).at("total_time_s").get<double>() * 1e3;
    char expected[64];
    std::snprintf(expected, sizeof expected, ">Outcome: engaged in %.2f ms<", total_ms);
    EXPECT_NE(svg.find(expected), std::string::npos) << expected;
  }
  EXPECT_EQ(svg.find("Cause:"), std::string::npos);
  // The synchronisation band behind the phase strip and each of the five panels.
  int bands = 0;
  for (std::size_t at = svg.find("<polygon fill = 'rgb(253, 226, 200)'"); at != std::string::npos;
       at = svg.find("<polygon fill = 'rgb(253, 226, 200)'", at + 1))
    ++bands;
  EXPECT_EQ(bands, 6);

  // A failure: the outcome, its cause and a mark at the failure time.
  const test::CliResult bad = test::run_cli(dct6() + "--set gears.4.chamfer.angle_deg=12 simulate --out '" + (dir / "bad").string() + "'", dir);
  ASSERT_EQ(bad.exit_code, 1) << bad.err;
  const std::string failed = test::read_text(dir / "bad" / "engagement.svg");
  EXPECT_NE(failed.find(">Outcome: early_unblocking in synchronisation at"), std::string::npos);
  EXPECT_NE(failed.find(">Cause: blocking torque exceeds cone torque at contact"), std::string::npos);
  EXPECT_NE(failed.find("stroke='rgb(192,   0,   0)'"), std::string::npos) << "the failure line";
  // A title names only what the run reached: no "psi_0 = -", no "not_reached".
  EXPECT_EQ(failed.find("psi_0 = -"), std::string::npos);
  EXPECT_EQ(failed.find("not_reached"), std::string::npos);

  // A failure between torques draws the capacity it failed against and the drag it cites, with
  // the values of its cause, over the whole time axis.
  const test::CliResult stuck = test::run_cli(dct6() + "--set gears.4.cone.angle_deg=4 --set gears.4.oil.temperature_c=-20 simulate --json --out '" +
                                                  (dir / "stuck").string() + "'",
                                              dir);
  ASSERT_EQ(stuck.exit_code, 1) << stuck.err;
  const std::string cause = nlohmann::json::parse(stuck.out).at("cause").get<std::string>();
  ASSERT_EQ(cause.rfind("largest opposing drag ", 0), 0u) << cause;
  const double drag_nm = std::stod(cause.substr(22)), capacity_nm = std::stod(cause.substr(cause.find("T_C,max = ") + 10));
  char capacity[64], drag[64];
  std::snprintf(capacity, sizeof capacity, "capacity %.2f N m", capacity_nm);
  std::snprintf(drag, sizeof drag, "drag cited -%.2f N m", drag_nm);
  const auto stuck_series = test::svg_series(test::read_text(dir / "stuck" / "engagement.svg"));
  for (const char* title : {capacity, drag}) {
    const test::SvgSeries* s = test::series_titled(stuck_series, title);
    ASSERT_NE(s, nullptr) << title;
    EXPECT_TRUE(s->visible_stroke && s->key_sample) << title;
  }
  // The trace's torques: positive cone torque drives synchronisation, positive drag opposes it.
  const std::string csv = test::read_text(dir / "ok" / "trace.csv");
  EXPECT_NE(csv.find(",cone_torque_nm,chamfer_torque_nm,drag_opposing_nm,"), std::string::npos);
  fs::remove_all(dir);
}

// What a person sees of one figure: every text on the page (a title that does not fit is cut),
// no legend entry over a plot area, the plots at least 55 % of the page's width, no two phase
// names on top of each other.
void expect_readable_layout(const fs::path& svg_file) {
  const test::SvgLayout l = test::svg_layout(test::read_text(svg_file));
  const std::string name = svg_file.parent_path().filename().string() + "/" + svg_file.filename().string();
  ASSERT_GT(l.width, 0) << name;
  ASSERT_FALSE(l.plot_areas.empty()) << name;
  double left = l.width, right = 0;
  for (const test::SvgBox& p : l.plot_areas) {
    left = std::min(left, p.left);
    right = std::max(right, p.right);
  }
  EXPECT_GE(right - left, 0.55 * l.width) << name << ": the plots take " << (right - left) / l.width * 100 << " % of the width";
  const std::set<std::string> phases = {"pressure build-up", "free travel 1", "synchronisation", "unblocking", "free travel 2", "indexing", "final travel"};
  std::vector<test::SvgBox> phase_names;
  for (const test::SvgText& t : l.texts) {
    const test::SvgBox b = t.box();
    if (t.rotated) {
      EXPECT_TRUE(b.top >= 0 && b.bottom <= l.height) << name << ": '" << t.text << "' runs off the page";
    } else {
      EXPECT_TRUE(b.left >= -1 && b.right <= l.width + 1) << name << ": '" << t.text << "' runs off the page (" << b.left << " to "
                                                          << b.right << " of " << l.width << ")";
    }
    if (t.key_entry) {
      for (const test::SvgBox& p : l.plot_areas) EXPECT_FALSE(b.overlaps(p)) << name << ": legend entry '" << t.text << "' over a plot";
    }
    if (phases.count(t.text)) {
      for (const test::SvgBox& other : phase_names) {
        EXPECT_FALSE(b.overlaps(other)) << name << ": phase name '" << t.text << "' on another";
      }
      phase_names.push_back(b);
    }
  }
}

TEST(Figures, TitlesFitAndLegendsStayOutsideThePlots) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "ten commands' figures take minutes under ASan; the commands run there in their own tests";
#endif
  const auto dir = test::scratch_dir("figures_layout");
  int svgs = 0;
  for (const std::string args : {"simulate", "--set gears.4.cone.angle_deg=4 --set gears.4.oil.temperature_c=-20 simulate", "maps --gear 2",
                                 "dragmap --speeds 6 --oil-temp 40,-20", "sweep --param cone.angle_deg --values 6.5,7,7.5,8,8.5",
                                 "check --gear 4", "sensitivity --gear 4", "pareto --gear 4 --versus cone_diameter --points 2 --max-evaluations 20",
                                 "optimise --gear 4 --solver nlopt --max-evaluations 20",
                                 "study --gear 4 --samples 40 --vary cone.angle_deg=uniform:6:8 --vary chamfer.angle_deg=uniform:50:62 "
                                 "--vary cone.friction_dynamic=normal:0.01"}) {
    const fs::path out = dir / std::to_string(svgs);
    const test::CliResult r = test::run_cli(dct6() + args + " --out '" + out.string() + "'", dir);
    ASSERT_LE(r.exit_code, 1) << args << r.err;
    int here = 0;
    for (const auto& entry : fs::directory_iterator(out))
      if (entry.path().extension() == ".svg") {
        ++here;
        expect_readable_layout(entry.path());
      }
    EXPECT_GT(here, 0) << args;
    svgs += here;
  }
  EXPECT_GE(svgs, 25);
  fs::remove_all(dir);
}

TEST(FigureLayout, LongTitlesBreakAtSpacesToFitTheirCanvas) {
  const std::string title = "Gear 4: peak drag opposing synchronisation against the synchroniser's capacity, every shift into the gear at 40 degC";
  EXPECT_EQ(report::wrap_words(title, 200), std::vector<std::string>{title});
  const auto lines = report::wrap_words(title, 40);
  ASSERT_GE(lines.size(), 3u);
  std::string joined;
  for (const std::string& line : lines) {
    EXPECT_LE(line.size(), 40u) << line;
    EXPECT_NE(line.front(), ' ');
    joined += (joined.empty() ? "" : " ") + line;
  }
  EXPECT_EQ(joined, title);
  EXPECT_EQ(report::wrap_words("a_single_word_longer_than_the_line", 10).size(), 1u);
  // On a narrow canvas the title command joins its lines with gnuplot's newline.
  const std::string command = report::title_command(title, report::Canvas{500, 400});
  EXPECT_NE(command.find(".\"\\n\"."), std::string::npos) << command;
  EXPECT_EQ(report::title_command(title, report::Canvas{1400, 400}).find("\\n"), std::string::npos);
}

TEST(Figures, ReportIsFitForADesignReview) {
  const auto dir = test::scratch_dir("figures_report");
  const fs::path out = dir / "r";
  const test::CliResult r = test::run_cli(dct6() + "check --out '" + out.string() + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string html = test::read_text(out / "report.html");
  const std::string md = test::read_text(out / "report.md");
  // The verdict banner: the failing gear, its constraints with worst points, and a fix.
  EXPECT_NE(html.find("<section id=\"verdict\" class=\"banner fail\">"), std::string::npos);
  { // the banner's margin and worst point are check.json's of the same run
    const nlohmann::json check = nlohmann::json::parse(test::read_text(out / "check.json"));
    const nlohmann::json* block_out = nullptr;
    for (const auto& c : check["gears"][0]["constraints"])
      if (c["name"] == "block_out") block_out = &c;
    ASSERT_NE(block_out, nullptr);
    char expected[160];
    // indexing shares block_out's limit and worst point: the two are named together, once.
    std::snprintf(expected, sizeof expected, "Gear 1 fails block_out and indexing (margin %.1f %%, worst at 2-1 downshift, %.0f rpm, %.0f degC)",
                  (*block_out)["margin"].get<double>() * 100, (*block_out)["worst_point"]["engine_speed_rpm"].get<double>(),
                  (*block_out)["worst_point"]["oil_temp_c"].get<double>());
    EXPECT_NE(html.find(expected), std::string::npos) << expected;
  }
  EXPECT_NE(html.find("<ul class=\"fixes\">\n<li>Gear 1"), std::string::npos);
  EXPECT_NE(md.find("**Verdict: INFEASIBLE**"), std::string::npos);
  // Contents linking every section and gear, the summary's gears linking theirs; the manual is
  // copied beside the report and linked relatively, never as a path of this machine.
  EXPECT_NE(html.find("<ul class=\"toc\">"), std::string::npos);
  for (int g = 1; g <= 6; ++g) {
    const std::string id = "gear-" + std::to_string(g);
    EXPECT_NE(html.find("<section id=\"" + id + "\""), std::string::npos) << id;
    EXPECT_NE(md.find("<a id=\"" + id + "\"></a>"), std::string::npos) << id;
    std::size_t links = 0;
    for (std::size_t at = html.find("href=\"#" + id + "\""); at != std::string::npos; at = html.find("href=\"#" + id + "\"", at + 1)) ++links;
    EXPECT_EQ(links, 2u) << id << ": the contents and the summary";
  }
  EXPECT_EQ(html.find("file://"), std::string::npos);
  EXPECT_EQ(md.find("file://"), std::string::npos);
  for (const char* manual : {"theory_model.md", "theory_drag.md", "theory_decisions.md"}) {
    EXPECT_NE(html.find(std::string("href=\"") + manual + "\""), std::string::npos) << manual;
    EXPECT_GT(fs::file_size(out / manual), 10000u) << manual;
    // Inside the copies, every link to a manual names a copy beside it (issue 40: they were dead).
    const std::string copy = test::read_text(out / manual);
    for (std::size_t at = copy.find("]("); at != std::string::npos; at = copy.find("](", at + 2)) {
      const std::string target = copy.substr(at + 2, copy.find(')', at) - at - 2);
      if (target.find("://") != std::string::npos || target.rfind('#', 0) == 0) continue;
      EXPECT_TRUE(fs::exists(out / target.substr(0, target.find('#')))) << manual << " links " << target;
    }
  }
  EXPECT_NE(test::read_text(out / "theory_model.md").find("[drag.md](theory_drag.md)"), std::string::npos);
  // The other gears' differences name full keys; columns equal on every gear are one; a margin
  // tight on every gear is said once, not toned.
  const std::string differences = md.substr(md.find(", where it differs"));
  EXPECT_NE(differences.find("\n  cone.count "), std::string::npos);
  EXPECT_EQ(differences.find("\n  count "), std::string::npos);
  EXPECT_NE(html.find("<th>block_out = indexing</th>"), std::string::npos);
  EXPECT_NE(html.find("<code>cone_lock</code> is within 10 % on every gear"), std::string::npos);
  // Coverage: dct6 checks 40 degC only, so the cold-oil warning is there.
  EXPECT_NE(html.find("Drag maps cover oil at 40 degC and engine speeds 1000-6000 rpm"), std::string::npos);
  EXPECT_NE(html.find("id=\"cold-warning\""), std::string::npos);
  // Provenance agrees with the JSON written beside it.
  const nlohmann::json check = nlohmann::json::parse(test::read_text(out / "check.json"));
  EXPECT_NE(html.find(check["provenance"]["case_sha256"].get<std::string>()), std::string::npos);
  EXPECT_NE(html.find("check --out"), std::string::npos);
  // Numbered figures in order, each caption naming its files, and those files written.
  int expected = 1;
  for (std::size_t at = html.find("<figcaption><b>Figure "); at != std::string::npos;
       at = html.find("<figcaption><b>Figure ", at + 1), ++expected) {
    const std::size_t number = at + std::string("<figcaption><b>Figure ").size();
    EXPECT_EQ(std::stoi(html.substr(number)), expected);
    const std::size_t files = html.find("Files: ", at), end = html.find("</figcaption>", at);
    ASSERT_LT(files, end) << "figure " << expected << " names no files";
    const std::string names = html.substr(files + 7, end - files - 7); // "figNN_x.svg, figNN_x.png."
    const std::string svg = names.substr(0, names.find(", ")), png = names.substr(names.find(", ") + 2, names.size() - names.find(", ") - 3);
    EXPECT_EQ(svg.rfind("fig", 0), 0u) << svg;
    EXPECT_GT(fs::file_size(out / svg), 1000u) << svg;
    EXPECT_GT(fs::file_size(out / png), 1000u) << png;
  }
  EXPECT_EQ(expected - 1, 30) << "five figures for each of six gears (drag map, Pi_C, Pi_I, engagement, design window)";
  // Print: A4, figures kept whole, colours kept, and violations marked in text as well.
  EXPECT_NE(html.find("@page{size:A4"), std::string::npos);
  EXPECT_NE(html.find("print-color-adjust:exact"), std::string::npos);
  // Gear 1's worst violated margin as the same run's check.json has it, to the report's 0.1 %.
  double worst_margin = 0;
  for (const auto& c : check["gears"][0]["constraints"]) worst_margin = std::min(worst_margin, c["margin"].get<double>());
  ASSERT_LT(worst_margin, 0) << "dct6's gear 1 blocks out at 6000 rpm";
  char violated[64];
  std::snprintf(violated, sizeof violated, "%.1f %% \u2717 violated", worst_margin * 100);
  EXPECT_NE(html.find(violated), std::string::npos) << violated;
  // The inputs with units and what the case assumes.
  EXPECT_NE(html.find("supply_pressure_bar"), std::string::npos);
  EXPECT_NE(html.find("<code>actuator.supply_pressure_bar</code></td><td class=\"l\">20.0</td><td class=\"l\">assumed: DCT shift-actuator line pressure"),
            std::string::npos);

  // With cold oil in the map the warning goes.
  const test::CliResult cold = test::run_cli(dct6() + "check --gear 4 --oil-temp 40,-20 --out '" + (dir / "cold").string() + "'", dir);
  ASSERT_EQ(cold.exit_code, 0) << cold.err;
  const std::string cold_html = test::read_text(dir / "cold" / "report.html");
  EXPECT_EQ(cold_html.find("id=\"cold-warning\""), std::string::npos);
  EXPECT_NE(cold_html.find("Drag maps cover oil at -20, 40 degC"), std::string::npos);
  fs::remove_all(dir);
}

// The design charts show where a design is feasible: regions shaded on both sides of the limit,
// the limit scaled by the cone count, the design with its friction-scatter box.
TEST(Figures, DesignChartsShadeTheFeasibleRegionAndShowTheScatterBox) {
  const auto dir = test::scratch_dir("figures_charts");
  const test::CliResult r = test::run_cli(dct6() + "maps --gear 2 --out '" + (dir / "m").string() + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* name : {"pi_c_map.svg", "pi_i_map.svg"}) {
    const std::string svg = test::read_text(dir / "m" / name);
    EXPECT_NE(svg.find("fill = 'rgb(227, 242, 227)'"), std::string::npos) << name << ": feasible region";
    EXPECT_NE(svg.find("fill = 'rgb(249, 224, 224)'"), std::string::npos) << name << ": failing region";
    bool box = false;
    for (const auto& s : test::svg_series(svg))
      if (s.title.rfind("friction scatter", 0) == 0) box = s.subpaths >= 2; // its legend box and the box itself
    EXPECT_TRUE(box) << name;
  }
  const std::string pi_c = test::read_text(dir / "m" / "pi_c_map.svg");
  EXPECT_NE(pi_c.find("n_c = 2"), std::string::npos) << "gear 2 is a double cone";
  EXPECT_NE(pi_c.find(">cone locks (mu_C,S / sin alpha >= 1 - lock margin)<"), std::string::npos) << "the condition of every cone count";
  fs::remove_all(dir);
}

// Issue 23: each chart's limit is where its constraint module's margin is zero, and the design's
// dot lies on the side of it that the module's sign says: dct6 gear 4 with a 55 deg chamfer fails
// blocking (-3.4 %), and its dot at the low-end friction blocking weighs lies above the line.
TEST(FigureLayout, ChartLimitsAreWhereTheirModulesHaveZeroMargin) {
  model::Case c = cases::load_case_file(test::bundled_case("dct6.toml")).gear(4);
  c.chamfer.angle_rad = 55 * model::kPi / 180;
  const report::ChartLimits l = report::chart_limits(c);
  EXPECT_LT(l.blocking_margin, 0);
  EXPECT_NEAR(l.blocking_margin, -0.034, 0.001);
  EXPECT_GT(l.design_pi_i_low, l.blocking_pi_i) << "the dot in the failing region, as check says";
  EXPECT_EQ(l.design_pi_c_static < l.lock_pi_c, l.lock_margin > 0);
  // The lock line: a static friction that puts the design on it has zero cone_lock margin.
  model::Case on_lock = c;
  on_lock.cone.friction_static = l.lock_pi_c * std::sin(c.cone.angle_rad) / c.cone.count;
  EXPECT_NEAR(constraints::cone_lock(on_lock).margin, 0.0, 1e-12);
  EXPECT_NEAR(l.lock_pi_c, c.cone.count * (1 - c.requirements.lock_margin), 1e-12) << "n_c (1 - margin), not n_c";
  // The blocking line: the chamfer angle whose low-friction Pi_I is on it has zero blocking margin.
  double lo = 40, hi = 80; // Pi_I falls as the chamfer angle rises
  model::Case on_block = c;
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    on_block.chamfer.angle_rad = mid * model::kPi / 180;
    (report::chart_limits(on_block).design_pi_i_low > l.blocking_pi_i ? lo : hi) = mid;
  }
  EXPECT_NEAR(constraints::blocking(on_block).margin, 0.0, 1e-9);
  // Two cones: the lock condition is per cone, so the line is at 2 (1 - margin).
  model::Case two = c;
  two.cone.count = 2;
  EXPECT_NEAR(report::chart_limits(two).lock_pi_c, 2 * (1 - c.requirements.lock_margin), 1e-12);
}

TEST(FigureLayout, TheDragMapChartDrawsTheQuantityEachLimitChecks) {
  // Issue 36 item 3: the report's drag-map figure drew the peak drag against the block-out limit
  // (gear 1 at -20 degC: 218.7 N m drawn, 204.2 N m checked, the drag at synchronism). Each
  // limit's line now has the quantity it checks beside it, read from the same assessment.
  const model::Case c = cases::load_case_file(test::bundled_case("dct6.toml")).gear(1);
  const constraints::GearAssessment a = constraints::assess_gear(c, {-20 + model::kCelsiusToKelvin});
  const report::DragChart chart = report::drag_chart(a);
  ASSERT_FALSE(chart.series.empty());
  double peak = -1e300, at_sync = -1e300;
  bool block_out_drawn = false;
  const constraints::ConstraintResult *sync = nullptr, *block = nullptr, *index = nullptr;
  for (const auto& r : a.constraints) {
    if (r.name == constraints::names::kSyncCapacity) sync = &r;
    if (r.name == constraints::names::kBlockOut) block = &r;
    if (r.name == constraints::names::kIndexing) index = &r;
  }
  ASSERT_TRUE(sync && block && index);
  for (const auto& s : chart.series)
    for (std::size_t i = 0; i < s.engine_rpm.size(); ++i) {
      peak = std::max(peak, s.peak_opposing_nm[i]);
      at_sync = std::max(at_sync, s.at_synchronism_nm[i]);
      block_out_drawn = block_out_drawn || std::abs(s.at_synchronism_nm[i] - block->value) <= 1e-12 * std::abs(block->value);
    }
  EXPECT_DOUBLE_EQ(peak, sync->value);
  EXPECT_DOUBLE_EQ(at_sync, index->value);
  EXPECT_TRUE(block_out_drawn) << "block_out's worst drag " << block->value << " N m is not among the drawn points";
  EXPECT_LT(block->value, peak) << "the case this test was written for: the peak lies above the drag at synchronism";
  EXPECT_DOUBLE_EQ(chart.sync_limit_nm, sync->limit);
  EXPECT_DOUBLE_EQ(chart.block_out_limit_nm, block->limit);
  EXPECT_DOUBLE_EQ(chart.indexing_limit_nm, index->limit);
}

TEST(FigureLayout, AssumedValuesAreReadFromKeysAndTableComments) {
  const std::string text = "[case]\nname = \"a # not a comment\"  # assumed? no: this is the name\n"
                           "[actuator]\nsupply_pressure_bar = 20.0   # assumed: line pressure\npiston_diameter_mm = 15.0\n"
                           "[clutch1]   # all assumed (a generic pack)\nplates = 6\n\n[gears.2]  # assumed: double cone\ncone.count = 2\n"
                           "[ring]\nmass_kg = 0.06\n";
  const auto values = cases::assumed_values(text);
  ASSERT_EQ(values.size(), 4u);
  EXPECT_EQ(values[0].key, "case.name"); // its comment says "assumed", though in a question
  EXPECT_EQ(values[0].value, "\"a # not a comment\"");
  EXPECT_EQ(values[1].key, "actuator.supply_pressure_bar");
  EXPECT_EQ(values[1].value, "20.0");
  EXPECT_EQ(values[1].reason, "assumed: line pressure");
  EXPECT_EQ(values[1].line, 4);
  EXPECT_EQ(values[2].key, "clutch1.plates");
  EXPECT_EQ(values[2].reason, "all assumed (a generic pack)");
  EXPECT_EQ(values[3].key, "gears.2.cone.count");
}

// The data contract (README, "Output files"): every CSV column appears once and names its unit,
// or is one of the documented dimensionless or text columns.
TEST(DataContract, EveryCsvColumnIsUniqueAndNamesItsUnit) {
  const auto dir = test::scratch_dir("data_contract");
  const std::vector<std::string> units = {"_s", "_m", "_m_s", "_pa", "_rad_s", "_nm", "_n", "_rpm", "_c", "_deg", "_mm", "_j_mm2", "_w_mm2", "_rad", "_j",
                                          "_ms", "_pct"};
  const auto names_unit = [&units](const std::string& column) {
    for (const std::string& u : units)
      if (column.size() > u.size() && column.compare(column.size() - u.size(), u.size(), u) == 0) return true;
    return false;
  };
  const std::set<std::string> unitless = {"gear", "previous_gear", "shift", "outcome", "cause", "phase", "solver", "status",
                                          "index", "knee", "start", "ok", "feasible", "pi_c", "pi_i", "pi_d",
                                          "cone_friction", "chamfer_friction", "sample", "final_phase",
                                          // check's long tables: text, and numbers whose unit is the row's `unit` column
                                          "verdict", "fails", "scope", "constraint", "detail", "worst_shift", "fix", "free", "key",
                                          "nearest_limit", "apply", "item", "unit", "value", "limit", "from", "to", "scaled_distance"};
  int files = 0;
  for (const std::string args : {"simulate", "maps", "dragmap --gear 4 --speeds 3", "sweep --param cone.angle_deg --values 7,8",
                                 "pareto --gear 4 --versus cone_diameter --points 2 --max-evaluations 20",
                                 "optimise --gear 6 --solver nlopt --max-evaluations 20",
                                 "study --gear 4 --samples 20 --vary cone.angle_deg=normal:0.1 --vary oil.temperature_c=uniform:20:80",
                                 "check --gear 4 --set gears.4.chamfer.angle_deg=55"}) {
    const fs::path out = dir / std::to_string(files);
    const test::CliResult r = test::run_cli(dct6() + args + " --out '" + out.string() + "'", dir);
    ASSERT_LE(r.exit_code, 1) << args << r.err;
    for (const auto& entry : fs::directory_iterator(out)) {
      if (entry.path().extension() != ".csv") continue;
      ++files;
      const std::string text = test::read_text(entry.path());
      std::istringstream header(text.substr(0, text.find('\n')));
      std::set<std::string> seen;
      for (std::string column; std::getline(header, column, ',');) {
        EXPECT_TRUE(seen.insert(column).second) << entry.path().filename() << ": '" << column << "' twice";
        const bool margin = column.size() > 7 && column.compare(column.size() - 7, 7, "_margin") == 0;
        EXPECT_TRUE(names_unit(column) || unitless.count(column) || margin)
            << entry.path().filename() << ": '" << column << "' names no unit";
      }
    }
  }
  EXPECT_GE(files, 13) << "check --out's five tables too";
  fs::remove_all(dir);
}

// check reports geometry as one constraint and lists its conditions under the optimiser's names,
// so a margin column of optimise (radius_ratio_max_margin) is found in check.json.
TEST(DataContract, CheckNamesGeometrysConditionsAsTheOptimiserDoes) {
  const auto dir = test::scratch_dir("data_contract_geometry");
  const test::CliResult r = test::run_cli(dct6() + "check --gear 4 --json", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::set<std::string> names;
  double smallest = 1e9, reported = 0;
  const nlohmann::json check = nlohmann::json::parse(r.out);
  for (const auto& c : check["gears"][0]["constraints"])
    if (c["name"] == "geometry") {
      reported = c["margin"].get<double>();
      for (const auto& t : c["conditions"]) {
        names.insert(t["name"].get<std::string>());
        smallest = std::min(smallest, t["margin"].get<double>());
      }
    }
  for (const char* name : {"radius_ratio_min", "radius_ratio_max", "sleeve_travel"}) EXPECT_TRUE(names.count(name)) << name;
  EXPECT_DOUBLE_EQ(reported, smallest) << "geometry's margin is its smallest condition's";
  fs::remove_all(dir);
}

} // namespace
} // namespace syncopt
