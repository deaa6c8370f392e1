# Figures and reports: gnuplot run without a shell (gnuplot.*), the interruption that cleans up
# after it (interrupt.*), the engagement, drag-map and dimensionless figures, check's report.
# The commit of the build, found at configure time and refreshed when HEAD moves.
find_package(Git QUIET)
set(SYNCOPT_GIT_COMMIT "unknown")
# `.git` is a folder in a clone and a file in a worktree: git says where HEAD and its ref are.
if(GIT_FOUND AND EXISTS "${PROJECT_SOURCE_DIR}/.git")
  execute_process(COMMAND "${GIT_EXECUTABLE}" rev-parse --short=12 HEAD WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                  OUTPUT_VARIABLE SYNCOPT_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE git_result)
  execute_process(COMMAND "${GIT_EXECUTABLE}" rev-parse --absolute-git-dir WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                  OUTPUT_VARIABLE git_dir OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE git_dir_result)
  if(NOT git_result EQUAL 0)
    set(SYNCOPT_GIT_COMMIT "unknown")
  endif()
  if(git_dir_result EQUAL 0 AND EXISTS "${git_dir}/HEAD")
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${git_dir}/HEAD")
    file(READ "${git_dir}/HEAD" git_head)
    if(git_head MATCHES "^ref: ([^\n]+)")
      string(STRIP "${CMAKE_MATCH_1}" git_ref)
      execute_process(COMMAND "${GIT_EXECUTABLE}" rev-parse --git-path "${git_ref}" WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                      OUTPUT_VARIABLE git_ref_path OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
      get_filename_component(git_ref_path "${git_ref_path}" ABSOLUTE BASE_DIR "${PROJECT_SOURCE_DIR}")
      if(EXISTS "${git_ref_path}")
        set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${git_ref_path}")
      endif()
    endif()
  endif()
endif()
configure_file(build_info.hpp.in "${PROJECT_BINARY_DIR}/generated/syncopt/report/build_info.hpp" @ONLY)

add_library(syncopt_report STATIC
  provenance.cpp
  duty_report.cpp
  life_report.cpp
  case_apply_json.cpp
  result_set.cpp
  life_figures.cpp
  transmission_report.cpp
  transmission_page.cpp
  fixes.cpp
  knob_table.cpp
  interrupt.cpp
  gnuplot.cpp
  key_words.cpp
  engagement_report.cpp
  dimensionless_maps.cpp
  drag_figures.cpp
  window_figure.cpp
  html.cpp
  document.cpp
  results_json.cpp
  gear_report.cpp
  study_figures.cpp
  calibration_report.cpp
  whatif_report.cpp
  check_report.cpp
  compare_report.cpp
  compare_page.cpp
  check_sheets.cpp
  prices_report.cpp
  assumptions_report.cpp
  optimise_files.cpp
  pareto_figure.cpp
  sensitivity_report.cpp
  sweep_figure.cpp
)
target_include_directories(syncopt_report PUBLIC $<BUILD_INTERFACE:${SYNCOPT_BUILD_INCLUDE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}> PRIVATE "${PROJECT_BINARY_DIR}/generated")
target_compile_definitions(syncopt_report PRIVATE SYNCOPT_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
target_link_libraries(syncopt_report PUBLIC syncopt_commands syncopt_study syncopt_calibration syncopt_design syncopt_constraints syncopt_cases syncopt_model Threads::Threads
                                     PRIVATE $<BUILD_INTERFACE:syncopt_warnings>)
