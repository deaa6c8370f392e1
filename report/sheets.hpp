#pragma once
// A result's tables as a spreadsheet holds them (issue 40 item 4): sheets of typed cells, numbers
// as numbers, units in the headings, the verdict cells toned as the report colours them. One
// description, rendered as CSV beside the report (report/) and as an .xlsx workbook (spreadsheet/).

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "syncopt/commands/check.hpp"
#include "syncopt/commands/sweep.hpp"
#include "syncopt/report/document.hpp"

namespace syncopt::report {

struct SheetColumn {
  std::string csv;     ///< the CSV's column name, its unit in it: "engagement_time_ms"
  std::string heading; ///< the workbook's heading: "engagement time [ms]"
};

struct SheetCell {
  bool is_number = false;
  double number = 0;
  std::string text;
  Tone tone = Tone::None;
};
inline SheetCell number_value(double v, Tone tone = Tone::None) { return {true, v, {}, tone}; }
inline SheetCell text_value(std::string t, Tone tone = Tone::None) { return {false, 0, std::move(t), tone}; }

struct Sheet {
  std::string name; ///< the sheet's tab and the CSV's stem: "margins"
  std::vector<SheetColumn> columns;
  std::vector<std::vector<SheetCell>> rows;
};

/// `check`'s tables: summary (a gear a row: verdict, times, what fails), margins (a gear and
/// constraint a row, its worst point), fixes (a change a row), inputs (every case key of the
/// checked gears, file units) and provenance (the JSON's provenance, flattened).
std::vector<Sheet> check_sheets(const commands::CheckResult& r, const nlohmann::json& provenance);

/// `sweep`'s table: a value a row (the value as a number where it is one), its outcome and cause,
/// total and synchronisation times and each phase's end in ms; then the provenance.
std::vector<Sheet> sweep_sheets(const commands::SweepResult& r, const nlohmann::json& provenance);

/// A sheet as CSV: its columns' csv names, numbers at full precision (17 significant digits).
std::string sheet_csv(const Sheet& s);

/// `check --out`'s tables beside the report, as (file name, CSV) pairs: check_summary.csv, ...
/// (the CLI's --out and Python's report() write these same files).
std::vector<std::pair<std::string, std::string>> check_csv_files(const commands::CheckResult& r, const nlohmann::json& provenance);

} // namespace syncopt::report
