#include "syncopt/spreadsheet/xlsx_workbook.hpp"

#include <xlsxwriter.h>

#include <algorithm>
#include <system_error>
#include <unistd.h>

#include "syncopt/report/result_set.hpp"

namespace syncopt::spreadsheet {
namespace {

// The report's cell colours (report_stylesheet's td.ok, td.tight, td.bad).
lxw_color_t fill_of(report::Tone t) {
  switch (t) {
    case report::Tone::Ok: return 0xBFE5BF;
    case report::Tone::Tight: return 0xF8E1A0;
    case report::Tone::Bad: return 0xF4B6B6;
    case report::Tone::None: break;
  }
  return 0;
}

// Excel's limits on a sheet's name: 31 characters, none of []:*?/\ .
std::string sheet_name(const std::string& name) {
  std::string out;
  for (char ch : name) out += std::string("[]:*?/\\").find(ch) == std::string::npos ? ch : '_';
  return out.substr(0, 31);
}

} // namespace

void check_workbook_path(const std::filesystem::path& path, const std::string& option) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (path.empty()) throw report::OutputError(option + ": an empty path; give a file name ending .xlsx");
  if (fs::is_directory(path, ec)) throw report::OutputError(option + ": " + path.string() + " is a directory; give a file name ending .xlsx");
  const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
  if (!fs::is_directory(parent, ec)) throw report::OutputError(option + ": " + parent.string() + " is not a directory");
}

void write_workbook(const std::vector<report::Sheet>& sheets, const std::filesystem::path& path, const std::string& option) {
  namespace fs = std::filesystem;
  std::error_code ec;
  check_workbook_path(path, option);
  const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
  // A temporary beside the file, renamed over it once closed: a failure leaves no half workbook.
  const fs::path temporary = parent / ("." + path.filename().string() + "." + std::to_string(::getpid()) + ".partial");
  lxw_workbook* book = workbook_new(temporary.c_str());
  if (!book) throw report::OutputError(option + ": cannot create " + temporary.string());
  lxw_format* heading = workbook_add_format(book);
  format_set_bold(heading);
  format_set_text_wrap(heading);
  format_set_align(heading, LXW_ALIGN_VERTICAL_TOP);
  lxw_format* toned[4] = {nullptr, nullptr, nullptr, nullptr};
  for (report::Tone t : {report::Tone::Ok, report::Tone::Tight, report::Tone::Bad}) {
    lxw_format* f = workbook_add_format(book);
    format_set_bg_color(f, fill_of(t));
    if (t == report::Tone::Bad) format_set_bold(f);
    toned[static_cast<int>(t)] = f;
  }
  for (const report::Sheet& s : sheets) {
    lxw_worksheet* w = workbook_add_worksheet(book, sheet_name(s.name).c_str());
    std::vector<std::size_t> width(s.columns.size(), 8);
    for (std::size_t c = 0; c < s.columns.size(); ++c) {
      worksheet_write_string(w, 0, static_cast<lxw_col_t>(c), s.columns[c].heading.c_str(), heading);
      width[c] = std::max(width[c], std::min<std::size_t>(s.columns[c].heading.size(), 24));
    }
    for (std::size_t r = 0; r < s.rows.size(); ++r)
      for (std::size_t c = 0; c < s.rows[r].size() && c < s.columns.size(); ++c) {
        const report::SheetCell& cell = s.rows[r][c];
        lxw_format* f = toned[static_cast<int>(cell.tone)];
        const auto row = static_cast<lxw_row_t>(r + 1);
        const auto col = static_cast<lxw_col_t>(c);
        if (cell.is_number) {
          worksheet_write_number(w, row, col, cell.number, f);
          width[c] = std::max<std::size_t>(width[c], 12);
        } else if (!cell.text.empty()) {
          worksheet_write_string(w, row, col, cell.text.c_str(), f);
          width[c] = std::max(width[c], std::min<std::size_t>(cell.text.size() + 1, 60));
        }
      }
    for (std::size_t c = 0; c < width.size(); ++c)
      worksheet_set_column(w, static_cast<lxw_col_t>(c), static_cast<lxw_col_t>(c), static_cast<double>(width[c]), nullptr);
    worksheet_freeze_panes(w, 1, 0);
  }
  const lxw_error closed = workbook_close(book);
  if (closed != LXW_NO_ERROR) {
    fs::remove(temporary, ec);
    throw report::OutputError(option + ": cannot write " + path.string() + ": " + lxw_strerror(closed));
  }
  fs::rename(temporary, path, ec);
  if (ec) {
    fs::remove(temporary, ec);
    throw report::OutputError(option + ": cannot write " + path.string() + ": " + ec.message());
  }
}

} // namespace syncopt::spreadsheet
