add_library(syncopt_cases
  case_schema.cpp
  case_loader.cpp
  case_relations.cpp
  case_writer.cpp
  case_edit.cpp
  input_guard.cpp
  csv_table.cpp
  number_text.cpp
  assumptions.cpp
)
target_include_directories(syncopt_cases PUBLIC $<BUILD_INTERFACE:${SYNCOPT_BUILD_INCLUDE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(syncopt_cases PRIVATE SYNCOPT_CASES_DIR="${SYNCOPT_CASES_DIR}")
target_link_libraries(syncopt_cases
  PUBLIC syncopt_model nlohmann_json::nlohmann_json
  PRIVATE tomlplusplus::tomlplusplus $<BUILD_INTERFACE:syncopt_warnings>)
