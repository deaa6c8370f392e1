#include <algorithm>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "syncopt/report/fixes.hpp"
#include "syncopt/apps/commands.hpp"
#include "syncopt/apps/progress.hpp"
#include "syncopt/calibration/calibration.hpp"
#include "syncopt/commands/calibrate.hpp"
#include "syncopt/cases/case_writer.hpp"
#include "syncopt/common/enum_names.hpp"
#include "syncopt/report/calibration_report.hpp"
#include "syncopt/report/interrupt.hpp"

namespace syncopt::apps {
namespace {

// The traces' notes on stderr, as warnings are.
commands::RunControl noting(commands::RunControl run) {
  run.say = [](const std::string& note) { std::cerr << "syncopt: note: " << note << "\n"; };
  return run;
}

std::string file_stem(const std::string& source, std::size_t index) {
  return "trace" + std::to_string(index + 1) + "_" + std::filesystem::path(source).stem().string();
}

// Per trace its overlay as data and as figures; returns each trace's SVG and its file name.
std::pair<std::vector<std::string>, std::vector<std::string>> add_overlays(OutputFiles& files,
                                                                           const std::vector<calibration::TraceComparison>& traces) {
  std::vector<std::string> svgs(traces.size()), names(traces.size());
  for (std::size_t i = 0; i < traces.size(); ++i) {
    const std::string stem = file_stem(traces[i].source, i) + "_overlay";
    files.add(stem + ".csv", report::overlay_csv(traces[i]));
    for (const auto& f : report::overlay_figures(traces[i], stem)) {
      if (f.name == stem + ".svg") svgs[i] = f.content, names[i] = f.name;
      files.add(f.name, f.content);
    }
  }
  return {svgs, names};
}

} // namespace

int run_calibrate(const CommonOptions& options, const CalibrateOptions& cli) {
  commands::CalibrateOptions typed;
  for (const std::string& f : cli.fit) typed.fit.push_back(calibration::parse_fit_key(f));
  typed.loss = common::choice_from<optim::RobustLoss>("--loss", cli.loss);
  typed.loss_scale = cli.loss_scale;
  typed.max_iterations = cli.max_iterations;
  typed.max_simulations = cli.max_simulations;
  std::vector<std::string> keys;
  for (const auto& f : typed.fit) keys.push_back(f.key);
  std::optional<Progress> bar;
  const commands::RunControl run = noting(counted_run(options, bar, "calibrate", "iterations (at most)"));
  const cases::CaseSource source = case_source(options);
  const commands::CalibrateResult fit = commands::calibrate(source, options.sets, cli.manifest, typed, run, [&](int iteration, const std::vector<double>& best) {
    std::string kept;
    for (std::size_t j = 0; j < keys.size() && j < best.size(); ++j) kept += " --set " + keys[j] + "=" + common::shortest_number(best[j]);
    report::set_interrupt_note("the best point so far (iteration " + std::to_string(iteration) + "):" + kept + "; nothing was written");
  });
  if (bar) bar->finish();
  const calibration::CalibrationResult& r = fit.result;

  const cases::CaseSet base = source.resolve(options.sets);
  nlohmann::json json = report::calibration_json(r);
  json["manifest"] = cli.manifest;
  json["case"] = base.source;
  json = with_provenance(std::move(json), base);
  if (options.json) std::cout << json.dump(2) << "\n";
  else {
    std::cout << "calibration of " << base.source << " to the " << r.traces.size() << " trace(s) of " << cli.manifest << "\n"
              << report::calibration_text(r);
    if (r.estimates() && !r.overrides.empty()) { // the fit as the one command that writes it into the case
      std::string words;
      for (const std::string& s : r.overrides) words += (words.empty() ? "" : " ") + std::string("--set ") + s;
      std::cout << "\nto write the fitted values into the case (validate on other traces first):\n  "
                << report::case_apply_line(base.source, words) << "\n";
    }
  }

  if (!options.out_dir.empty() && !r.overrides.empty()) {
    std::vector<std::string> sets = options.sets;
    sets.insert(sets.end(), r.overrides.begin(), r.overrides.end());
    const cases::CaseSet fitted = source.resolve(sets);
    OutputFiles files(options.out_dir);
    files.add("calibration.json", json.dump(2) + "\n");
    files.add("calibration.txt", report::calibration_text(r));
    files.add("calibrated.toml", report::calibrated_case_toml(cases::case_to_toml(fitted.gear(fit.gear)), r));
    const auto [svgs, names] = add_overlays(files, r.traces);
    const report::Document doc = report::calibration_document(r, base.source, cli.manifest, svgs, names, report::provenance_of(base));
    files.add("report.md", report::to_markdown(doc));
    files.add("report.html", report::to_html(doc));
    say_written(files.commit(), options);
  }
  return r.estimates() ? kSuccess : kResultFailed;
}

int run_validate(const CommonOptions& options, const std::string& manifest) {
  commands::RunControl run;
  run.threads = options.threads;
  const cases::CaseSource source = case_source(options);
  const commands::ValidateResult v = commands::validate(source, options.sets, manifest, noting(run));
  const cases::CaseSet base = source.resolve(options.sets);
  nlohmann::json json = report::validation_json(v);
  json["manifest"] = manifest;
  json["case"] = base.source;
  json = with_provenance(std::move(json), base);
  if (options.json) std::cout << json.dump(2) << "\n";
  else {
    std::cout << "validation of " << base.source << " against the " << v.traces.size() << " trace(s) of " << manifest << ": "
              << (!v.tolerance_given  ? "no tolerance given (the manifest states none; each channel's RMS is compared with its noise below)"
                  : v.within_tolerance ? "within the manifest's tolerances"
                                       : "OUTSIDE the manifest's tolerances")
              << (v.all_engaged ? "" : "; a simulated shift DOES NOT ENGAGE") << "\n";
    for (const auto& t : v.traces) std::cout << report::trace_comparison_text(t);
  }
  if (!options.out_dir.empty()) {
    OutputFiles files(options.out_dir);
    files.add("validation.json", json.dump(2) + "\n");
    (void)add_overlays(files, v.traces);
    say_written(files.commit(), options);
  }
  return v.validated ? kSuccess : kResultFailed;
}

} // namespace syncopt::apps
