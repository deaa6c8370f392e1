#include <algorithm>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "apps/commands.hpp"
#include "apps/progress.hpp"
#include "calibration/calibration.hpp"
#include "cases/case_writer.hpp"
#include "common/enum_names.hpp"
#include "report/calibration_report.hpp"
#include "report/interrupt.hpp"

namespace syncopt::apps {
namespace {

calibration::Calibration load(const CommonOptions& options, const std::string& manifest) {
  calibration::Calibration cal(case_source(options), options.sets, calibration::read_manifest(manifest));
  for (const std::string& note : cal.notes()) std::cerr << "syncopt: note: " << note << "\n";
  return cal;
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
  const calibration::Calibration cal = load(options, cli.manifest);
  calibration::CalibrationOptions opts;
  for (const std::string& f : cli.fit) opts.fit.push_back(calibration::parse_fit_key(f));
  opts.solver.loss = common::choice_from<optim::RobustLoss>("--loss", cli.loss);
  opts.solver.loss_scale = cli.loss_scale;
  opts.solver.max_iterations = cli.max_iterations;
  opts.solver.max_evaluations = cli.max_simulations;
  opts.solver.threads = options.threads;
  std::vector<std::string> keys;
  for (const auto& f : opts.fit) keys.push_back(f.key);
  Progress bar(options, "calibrate", static_cast<std::size_t>(cli.max_iterations), "iterations (at most)");
  opts.solver.progress = [&](int iteration, double cost, double step, const std::vector<double>& best) {
    std::ostringstream note;
    note << "cost " << std::setprecision(6) << cost << ", step " << step;
    bar.set(static_cast<std::size_t>(iteration), note.str());
    std::string kept;
    for (std::size_t j = 0; j < keys.size() && j < best.size(); ++j) kept += " --set " + keys[j] + "=" + common::shortest_number(best[j]);
    report::set_interrupt_note("the best point so far (iteration " + std::to_string(iteration) + "):" + kept + "; nothing was written");
  };
  const calibration::CalibrationResult r = cal.calibrate(opts);
  bar.finish();

  const cases::CaseSet base = load_cases(options);
  nlohmann::json json = report::calibration_json(r);
  json["manifest"] = cli.manifest;
  json["case"] = base.source;
  json = with_provenance(std::move(json), base);
  if (options.json) std::cout << json.dump(2) << "\n";
  else std::cout << "calibration of " << base.source << " to the " << r.traces.size() << " trace(s) of " << cli.manifest << "\n"
                 << report::calibration_text(r);

  if (!options.out_dir.empty() && !r.overrides.empty()) {
    std::vector<std::string> sets = options.sets;
    sets.insert(sets.end(), r.overrides.begin(), r.overrides.end());
    const cases::CaseSet fitted = case_source(options).resolve(sets);
    const int gear = cal.manifest().traces.front().gear.value_or(fitted.default_gear);
    OutputFiles files(options.out_dir);
    files.add("calibration.json", json.dump(2) + "\n");
    files.add("calibration.txt", report::calibration_text(r));
    files.add("calibrated.toml", report::calibrated_case_toml(cases::case_to_toml(fitted.gear(gear)), r));
    const auto [svgs, names] = add_overlays(files, r.traces);
    const report::Document doc = report::calibration_document(r, base.source, cli.manifest, svgs, names, report::provenance_of(base));
    files.add("report.md", report::to_markdown(doc));
    files.add("report.html", report::to_html(doc));
    say_written(files.commit(), options);
  }
  return r.estimates() ? kSuccess : kResultFailed;
}

int run_validate(const CommonOptions& options, const std::string& manifest) {
  const calibration::Calibration cal = load(options, manifest);
  const std::vector<calibration::TraceComparison> traces = cal.validate();
  // Validated: every trace's simulated shift engages and meets every tolerance the manifest
  // states. A manifest that states none is not "within" anything: it says so, and the RMS
  // against the given noise is in each channel's line.
  const cases::CaseSet base = load_cases(options);
  nlohmann::json json = report::validation_json(traces);
  const bool validated = json["validated"].get<bool>(), any_tolerance = json["tolerance_given"].get<bool>();
  const bool within = !any_tolerance || json["within_tolerance"].get<bool>();
  json["manifest"] = manifest;
  json["case"] = base.source;
  json = with_provenance(std::move(json), base);
  if (options.json) std::cout << json.dump(2) << "\n";
  else {
    std::cout << "validation of " << base.source << " against the " << traces.size() << " trace(s) of " << manifest << ": "
              << (!any_tolerance ? "no tolerance given (the manifest states none; each channel's RMS is compared with its noise below)"
                  : within       ? "within the manifest's tolerances"
                                 : "OUTSIDE the manifest's tolerances")
              << (std::all_of(traces.begin(), traces.end(), [](const auto& t) { return t.engaged(); }) ? ""
                                                                                                     : "; a simulated shift DOES NOT ENGAGE")
              << "\n";
    for (const auto& t : traces) std::cout << report::trace_comparison_text(t);
  }
  if (!options.out_dir.empty()) {
    OutputFiles files(options.out_dir);
    files.add("validation.json", json.dump(2) + "\n");
    (void)add_overlays(files, traces);
    say_written(files.commit(), options);
  }
  return validated ? kSuccess : kResultFailed;
}

} // namespace syncopt::apps
