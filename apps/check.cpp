#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <sstream>

#include "syncopt/parallel/cancellation.hpp"
#include "syncopt/report/interrupt.hpp"
#include "syncopt/commands/feasibility.hpp"
#include "syncopt/apps/commands.hpp"
#include "syncopt/commands/check.hpp"
#include "syncopt/report/check_report.hpp"
#include "syncopt/apps/progress.hpp"
#include "syncopt/report/gear_report.hpp"
#include "syncopt/cases/assumptions.hpp"
#include "syncopt/cases/number_text.hpp"
#include "syncopt/common/text.hpp"
#include "syncopt/design/nearest_fix.hpp"
#include "syncopt/report/fixes.hpp"
#include "syncopt/report/knob_table.hpp"
#include "syncopt/report/sheets.hpp"
#include "syncopt/spreadsheet/xlsx_workbook.hpp"
#include "syncopt/parallel/work_pool.hpp"

#include <nlohmann/json.hpp>
#include "syncopt/constraints/assessment.hpp"
#include "syncopt/constraints/closed_form.hpp"
#include "syncopt/constraints/registry.hpp"
#include "syncopt/model/oil.hpp"

namespace syncopt::apps {

using namespace report; // figures, reports, interruption

std::string assessment_table(const std::vector<constraints::GearAssessment>& all) {
  std::ostringstream os;
  // The registry's constraints that judge any gear (a lined gear has the lining's too), each as
  // wide as its name needs; a gear not judged by one shows "-".
  std::vector<std::string> columns;
  for (const constraints::ConstraintSpec& s : constraints::registry())
    if (std::any_of(all.begin(), all.end(), [&](const constraints::GearAssessment& a) { return s.applies(a.design); })) columns.emplace_back(s.name);
  auto width = [](const std::string& name) { return static_cast<int>(std::max<std::size_t>(15, name.size() + 2)); };
  os << "gear  verdict     engaged [ms]";  // at the case's alignment; the mean over the pitch below
  for (const std::string& name : columns) os << std::setw(width(name)) << name;
  os << "\n";
  for (const auto& a : all) {
    os << std::setw(4) << a.design.gear.number << "  " << std::left << std::setw(10) << (a.feasible ? "feasible" : "INFEASIBLE")
       << std::right << std::setw(14);
    // A shift that does not engage has no time: "-" here, its outcome below (a name in this
    // column ran into the verdict's).
    if (a.engagement_time_s) os << std::fixed << std::setprecision(1) << *a.engagement_time_s * 1e3;
    else os << "-";
    for (const std::string& name : columns) {
      auto r = std::find_if(a.constraints.begin(), a.constraints.end(), [&](const constraints::ConstraintResult& c) { return c.name == name; });
      std::ostringstream cell;
      if (r == a.constraints.end()) cell << "- ";
      else cell << std::fixed << std::setprecision(1) << r->margin * 100 << " %" << (r->satisfied() ? " " : "!");
      const int w = width(name);
      os << (static_cast<int>(cell.str().size()) >= w ? " " : "") << std::setw(w) << cell.str(); // a huge margin keeps its column apart
    }
    os << "\n";
  }
  for (const auto& a : all)
    if (!a.engagement_time_s)
      os << "  gear " << a.design.gear.number << ": the design shift does not engage (" << model::name_of(a.shifts.front().result.outcome) << ")\n";
  os << "\ntooth alignments of the design shift (" << all.front().alignments.pitch_samples
     << " over one pitch, then tip on tip and a flank beside the tip on either side; failing bands located from "
     << all.front().alignments.bands.scanned << " over the pitch; feasible needs at most "
     << all.front().alignments.allowed_failing_fraction * 100 << " % of the pitch failing):\n";
  for (const auto& a : all) {
    os << "  gear " << a.design.gear.number << ": " << a.alignments.pitch_engaged() << " of " << a.alignments.pitch_samples
       << " over the pitch engaged";
    if (const auto mean = a.mean_engagement_time_s())
      os << " (mean " << std::fixed << std::setprecision(2) << *mean * 1e3 << " ms, as prices and sensitivity give it)";
    for (std::size_t k = static_cast<std::size_t>(a.alignments.pitch_samples); k < a.alignments.runs.size(); ++k)
      os << "; " << a.alignments.runs[k].what << ": " << model::name_of(a.alignments.runs[k].result.outcome);
    for (std::size_t k = 0; k < static_cast<std::size_t>(a.alignments.pitch_samples); ++k)
      if (a.alignments.runs[k].result.outcome != model::Outcome::Engaged) {
        os << "; first failing " << a.alignments.runs[k].what << ": " << model::name_of(a.alignments.runs[k].result.outcome);
        break;
      }
    os << "\n    " << report::bands_text(a.alignments) << "\n";
  }
  os << "\nwhat each verdict covers:\n";
  for (const auto& a : all) os << "  gear " << a.design.gear.number << ": " << constraints::scope_text(a) << "\n";
  os << "\nmargins: (limit - value) / limit; '!' marks a violated constraint. Worst points:\n";
  for (const auto& a : all)
    for (const auto& r : a.constraints)
      if (r.worst && (r.margin < 0.5 || !r.satisfied()))
        os << "  gear " << a.design.gear.number << " " << r.name << ": " << r.worst->what << ", "
           << std::fixed << std::setprecision(0) << r.worst->engine_speed_rpm << " rpm, " << r.worst->oil_temp_c << " degC\n";
  return os.str();
}

std::vector<commands::FixTolerance> fix_tolerances(const std::vector<std::string>& texts) {
  std::vector<commands::FixTolerance> out;
  for (const std::string& text : texts) {
    const std::size_t eq = text.find('=');
    std::string value = eq == std::string::npos ? "" : text.substr(eq + 1);
    for (const std::string sign : {"+-", "\u00b1"}) // "+-0.25" or the plus-minus sign
      if (value.rfind(sign, 0) == 0) value = value.substr(sign.size());
    double d = 0;
    const std::string why = eq == std::string::npos ? "give KEY=+-D" : cases::check_number("", value, {0, 1e6, ""}, &d);
    if (eq == std::string::npos || eq == 0 || !why.empty())
      throw common::InputError("--tolerance", "'" + text + "': give KEY=+-D, a design variable's case key and a finite tolerance in its unit (chamfer.angle_deg=+-0.25)");
    out.push_back({text.substr(0, eq), d});
  }
  return out;
}

int run_check(const CommonOptions& options, const std::string& gear_choice, const std::vector<double>& oil_temps_c, bool strict,
              const FixAsk& ask) {
  if (!ask.xlsx.empty()) spreadsheet::check_workbook_path(ask.xlsx, "--xlsx"); // before any work
  const cases::CaseSet set = load_cases(options);
  commands::CheckOptions o;
  if (gear_choice != "all") o.gear = std::stoi(gear_choice);
  o.oil_temps_c = oil_temps_c;
  o.fix_margin_pct = ask.margin_pct;
  o.tolerances = ask.tolerances;
  std::optional<Progress> bar;
  commands::RunControl run = counted_run(options, bar, "check", "gears assessed (drag map, design shifts)");
  run.say = [&](const std::string& line) {
    if (!options.quiet) std::cerr << "check: " << line << "\n";
  };
  const commands::CheckResult r = commands::check(set, o, run);
  const std::vector<constraints::GearAssessment> all = r.assessments();
  const nlohmann::json json = with_provenance(report::check_json(r), set);
  std::ostringstream text;
  text << "check, case " << set.source << ": " << (r.feasible ? "every gear feasible" : "INFEASIBLE") << "\n\n" << assessment_table(all);
  for (const commands::CheckedGear& g : r.gears)
    if (!g.assessment.feasible) text << fixes_text(g.fixes, g.assessment, g.address, set.source) << knob_table_text(g.knobs, set.source);
  if (options.json) std::cout << json.dump(2) << "\n";
  else std::cout << text.str();
  const std::vector<report::Sheet> sheets = report::check_sheets(r, json.at("provenance"));
  if (!ask.xlsx.empty()) {
    spreadsheet::write_workbook(sheets, ask.xlsx, "--xlsx");
    if (!options.quiet) std::cerr << "wrote " << ask.xlsx << " (" << sheets.size() << " sheets)\n";
  }
  if (!options.out_dir.empty()) {
    OutputFiles files(options.out_dir);
    // The report phase shows its own progress; Ctrl-C there keeps the finished check as a partial set.
    parallel::CancelToken token;
    std::optional<commands::FeasibilityEvidence> evidence;
    {
      const report::StopOnInterrupt stop(token, "the finished check (check.json, check.txt and its tables)");
      if (!options.quiet) std::cerr << "writing the report (sensitivities, design windows, gnuplot figures)...\n";
      std::optional<Progress> report_bar;
      commands::RunControl report_run = counted_run(options, report_bar, "check --out", "report items (sensitivities, design windows)");
      report_run.cancel = &token;
      try {
        evidence = commands::feasibility_evidence(set, r, report_run);
      } catch (const parallel::Cancelled&) {
        if (report_bar) report_bar->finish();
        nlohmann::json partial = json;
        partial["partial"] = "the report was interrupted: the check is finished, its report, figures, sensitivities and windows are not";
        files.add("check.json", partial.dump(2) + "\n");
        files.add("check.txt", text.str());
        for (const auto& [name, csv] : report::check_csv_files(r, json.at("provenance"))) files.add(name, csv);
        say_written(files.commit(), options);
        std::cerr << "syncopt: check interrupted in its report: the finished check is in " << options.out_dir
                  << " (check.json marked partial, check.txt); run it again for the report\n";
        return stop.exit_code();
      }
      if (report_bar) report_bar->finish();
    }
    const GearReport report = feasibility_report(set, r, *evidence);
    files.add("report.md", report.markdown);
    files.add("report.html", report.html);
    files.add("check.json", json.dump(2) + "\n");
    for (const auto& [name, csv] : report::check_csv_files(r, json.at("provenance"))) files.add(name, csv); // the report's tables, for a spreadsheet
    for (const auto& f : report.figures) files.add(f.name, f.content);
    say_written(files.commit(), options);
  }
  return strict && !r.feasible ? kResultFailed : kSuccess;
}

} // namespace syncopt::apps
