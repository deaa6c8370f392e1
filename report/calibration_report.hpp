#pragma once
// What `calibrate` and `validate` write: JSON for scripts, text for people, the calibrated case
// file (fitted values with their intervals and traces in comments) and each trace's overlay.

#include <string>

#include <nlohmann/json.hpp>

#include "syncopt/calibration/calibration.hpp"
#include "syncopt/commands/calibrate.hpp"
#include "syncopt/report/document.hpp"
#include "syncopt/report/gnuplot.hpp"
#include "syncopt/report/provenance.hpp"

namespace syncopt::report {

nlohmann::json trace_comparison_json(const calibration::TraceComparison& t);
/// `validate --json`'s verdict and traces (both front ends): validated (every simulated shift
/// engaged and every stated tolerance met), tolerance_given, within_tolerance (null where the
/// manifest states none) and each trace's comparison.
nlohmann::json validation_json(const commands::ValidateResult& v);
nlohmann::json calibration_json(const calibration::CalibrationResult& r);

std::string trace_comparison_text(const calibration::TraceComparison& t);
std::string calibration_text(const calibration::CalibrationResult& r);

/// The case with the fitted values as a loadable single-gear file: `case_toml` (cases::case_to_toml
/// of the calibrated case) with each fitted line commented with its interval and traces.
std::string calibrated_case_toml(const std::string& case_toml, const calibration::CalibrationResult& r);

/// time_s, then measured and simulated columns and their difference per channel.
std::string overlay_csv(const calibration::TraceComparison& t);

/// `stem`.svg and .png: per channel the measured samples and the simulated line, the residuals
/// below, on one time axis (the rig's clock, ms); the title names the trace and its RMS errors.
std::vector<Figure> overlay_figures(const calibration::TraceComparison& t, const std::string& stem);

/// The report of a calibration in check's format (report/document.hpp): the fitted values with
/// their intervals, the warnings, the correlations, and per trace its errors, phase ends and
/// overlay figure (`figures`: each trace's SVG, in trace order; empty without gnuplot).
Document calibration_document(const calibration::CalibrationResult& r, const std::string& case_source, const std::string& manifest,
                              const std::vector<std::string>& figure_svgs, const std::vector<std::string>& figure_files,
                              const Provenance& provenance);

} // namespace syncopt::report
