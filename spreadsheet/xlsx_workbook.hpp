#pragma once
// report::Sheet tables as an Excel workbook (`--xlsx FILE`): a sheet a table, its headings bold
// with their units, numbers as numbers, the toned cells filled as the report colours them, the
// columns sized to their text and the heading row frozen.

#include <filesystem>
#include <vector>

#include "syncopt/report/sheets.hpp"

namespace syncopt::spreadsheet {

/// Before any work: `path` names a file whose directory exists (not a directory itself); throws
/// report::OutputError naming `option`.
void check_workbook_path(const std::filesystem::path& path, const std::string& option);

/// Writes `sheets` to `path`, whole or not at all (a temporary beside it, then renamed); throws
/// report::OutputError naming `option` and the path where it cannot.
void write_workbook(const std::vector<report::Sheet>& sheets, const std::filesystem::path& path, const std::string& option);

} // namespace syncopt::spreadsheet
