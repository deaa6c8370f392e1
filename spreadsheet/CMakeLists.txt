# The .xlsx renderer of report::Sheet (Debian's libxlsxwriter): the CLI's --xlsx. Not part of the
# installed library (a consumer of syncopt's libraries does not need libxlsxwriter).
find_package(PkgConfig REQUIRED)
pkg_check_modules(XLSXWRITER REQUIRED IMPORTED_TARGET xlsxwriter)
add_library(syncopt_spreadsheet STATIC xlsx_workbook.cpp)
target_include_directories(syncopt_spreadsheet PUBLIC $<BUILD_INTERFACE:${SYNCOPT_BUILD_INCLUDE_DIR}>)
target_link_libraries(syncopt_spreadsheet PUBLIC syncopt_report PRIVATE PkgConfig::XLSXWRITER $<BUILD_INTERFACE:syncopt_warnings>)
