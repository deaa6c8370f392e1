// `syncopt sweep`: the paper's parameter study. One case value is varied, each value simulated;
// the outcomes, total and per-phase times, and the sleeve displacements overlaid (the paper's
// Figures 10-13).

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <optional>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "syncopt/report/sheets.hpp"
#include "syncopt/spreadsheet/xlsx_workbook.hpp"
#include "syncopt/common/text.hpp"
#include "syncopt/apps/commands.hpp"
#include "syncopt/commands/sweep.hpp"
#include "syncopt/apps/progress.hpp"
#include "syncopt/report/interrupt.hpp"
#include "syncopt/cases/case_schema.hpp"
#include "syncopt/report/colours.hpp"
#include "syncopt/report/engagement_report.hpp"
#include "syncopt/report/key_words.hpp"
#include "syncopt/report/sweep_figure.hpp"

namespace syncopt::apps {

using namespace report; // figures, reports, interruption

using common::csv_field;

std::vector<std::string> sweep_values(const SweepOptions& o) {
  if (!o.values.empty()) return o.values;
  std::vector<std::string> out;
  for (int i = 0; i < o.steps; ++i) {
    const double v = o.steps == 1 ? o.from : o.from + (o.to - o.from) * i / (o.steps - 1);
    std::ostringstream os;
    os << std::setprecision(12) << v;
    out.push_back(os.str());
  }
  return out;
}

namespace {
// The words that run the values an interrupted sweep did not: evenly spaced (a --from/--to/--steps
// sweep's tail on one thread) as a range, else the list.
std::string rest_words(const std::vector<std::string>& not_run) {
  std::vector<double> v;
  for (const std::string& text : not_run) {
    char* end = nullptr;
    const double x = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0' || !std::isfinite(x)) return "--values " + common::join(not_run, ",");
    v.push_back(x);
  }
  if (v.size() >= 3) {
    const double step = (v.back() - v.front()) / static_cast<double>(v.size() - 1);
    const double scale = std::max({std::abs(v.front()), std::abs(v.back()), std::abs(step)});
    bool even = step != 0;
    for (std::size_t i = 0; even && i < v.size(); ++i) even = std::abs(v[i] - (v.front() + static_cast<double>(i) * step)) <= 1e-9 * scale;
    if (even)
      return "--from " + common::shortest_number(v.front()) + " --to " + common::shortest_number(v.back()) + " --steps " + std::to_string(v.size());
  }
  return "--values " + common::join(not_run, ",");
}
} // namespace

int run_sweep(const CommonOptions& options, const SweepOptions& o) {
  if (!o.xlsx.empty()) spreadsheet::check_workbook_path(o.xlsx, "--xlsx"); // before any work
  commands::SweepOptions typed;
  typed.param = o.param;
  typed.values = sweep_values(o);
  if (o.gear > 0) typed.gear = o.gear;
  typed.trace_samples = options.out_dir.empty() ? 0 : report::kSweepFigureSamples;
  const std::vector<std::string>& values = typed.values;
  // Ctrl-C: the values simulated so far are kept and written, marked partial (exit 130).
  parallel::CancelToken token;
  const report::StopOnInterrupt stop(token, "the values simulated so far");
  std::optional<Progress> progress; // begins once every value is accepted
  commands::RunControl run = counted_run(options, progress, "sweep", "values of " + o.param);
  run.cancel = &token;
  commands::SweepResult swept;
  try {
    swept = commands::sweep(case_source(options), options.sets, typed, run);
  } catch (const commands::VariantError& e) {
    throw cases::CaseError(e); // in --set's words: the value is the command line's last --set
  }
  if (progress) progress->finish(); // interrupted: the count so far
  const std::vector<commands::SweepPoint>& points = swept.points;
  const std::vector<std::string>& not_run = swept.not_run;
  const int gear_number = swept.gear;
  const std::string& source_label = swept.source;

  nlohmann::json list = nlohmann::json::array();
  std::ostringstream csv, text;
  // The varied column is named by its key (with its unit); a failure says why.
  csv << std::setprecision(9) << csv_field(o.param) << ",outcome,cause,total_time_s,sync_time_s";
  for (int p = 0; p < model::kPhaseCount; ++p) csv << "," << model::name_of(static_cast<model::Phase>(p)) << "_end_s";
  csv << "\n";
  text << "sweep of " << o.param << ", gear " << gear_number << ", case " << source_label << "\n\n"
       << std::left << std::setw(14) << "value" << std::setw(20) << "outcome" << std::right << std::setw(12) << "total [ms]"
       << std::setw(11) << "sync [ms]";
  for (int p = 0; p < model::kPhaseCount; ++p) text << std::setw(8) << ("end " + std::to_string(p));
  text << "\n";
  for (const commands::SweepPoint& pt : points) {
    const auto& r = pt.result;
    list.push_back(report::sweep_point_json(pt.value, r));
    // A time the run did not reach is an empty cell in the CSV (as in study.csv) and "-" in the table.
    auto cell = [](bool has, double s) {
      std::ostringstream os;
      if (has) os << std::setprecision(9) << s;
      return os.str();
    };
    auto ms = [](bool has, double s, int decimals) {
      if (!has) return std::string("-");
      std::ostringstream os;
      os << std::fixed << std::setprecision(decimals) << s * 1e3;
      return os.str();
    };
    const bool engaged = r.total_time_s.has_value(), synced = r.sync_time_s.has_value();
    const double total_s = r.total_time_s.value_or(0), sync_s = r.sync_time_s.value_or(0);
    csv << csv_field(pt.value) << "," << model::name_of(r.outcome) << "," << csv_field(r.cause) << "," << cell(engaged, total_s) << ","
        << cell(synced, sync_s);
    text << std::left << std::setw(14) << pt.value << std::setw(20) << model::name_of(r.outcome) << std::right << std::setw(12)
         << ms(engaged, total_s, 2) << std::setw(11) << ms(synced, sync_s, 2);
    for (int p = 0; p < model::kPhaseCount; ++p) {
      const bool has = p < static_cast<int>(r.phases.size());
      const double end_s = has ? r.phases[p].end_s : 0;
      csv << "," << cell(has, end_s);
      text << std::setw(8) << ms(has, end_s, 1);
    }
    csv << "\n";
    text << std::defaultfloat << "\n";
  }
  nlohmann::json fields = {{"case", source_label}, {"gear", gear_number}, {"param", o.param}, {"points", list}};
  if (stop.interrupted()) {
    fields["partial"] = true; // interrupted: the values in not_run were not simulated
    fields["not_run"] = not_run;
    text << "\npartial: " << points.size() << " of " << values.size() << " values simulated (interrupted)\n";
  }
  const nlohmann::json json = with_provenance(fields, swept.cases);
  if (options.json) std::cout << json.dump(2) << "\n";
  else std::cout << text.str();
  if (!o.xlsx.empty()) { // interrupted: the values simulated so far, as the other outputs
    const std::vector<report::Sheet> sheets = report::sweep_sheets(swept, json.at("provenance"));
    spreadsheet::write_workbook(sheets, o.xlsx, "--xlsx");
    if (!options.quiet) std::cerr << "wrote " << o.xlsx << " (" << sheets.size() << " sheets)\n";
  }

  if (!options.out_dir.empty()) {
    OutputFiles files(options.out_dir);
    files.add("sweep.csv", csv.str());
    files.add("sweep.json", json.dump(2) + "\n");
    const auto figures = report::sweep_figures(o.param, points);
    for (const auto& f : figures) files.add(f.name, f.content);
    say_written(files.commit(), options);
  }
  if (stop.interrupted()) {
    std::cerr << "syncopt: sweep interrupted: " << points.size() << " of " << values.size() << " values simulated"
              << (options.out_dir.empty() ? "" : ", written to " + options.out_dir + " marked partial")
              << "; to run the rest: " << rest_words(not_run) << "\n";
    return stop.exit_code();
  }
  return kSuccess;
}

} // namespace syncopt::apps
