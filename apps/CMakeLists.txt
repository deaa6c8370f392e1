# Everything but main.cpp is a library, so that the tests reach the commands' building blocks.
add_library(syncopt_app STATIC
  cli_common.cpp
  progress.cpp
  case_check.cpp
  case_apply.cpp
  simulate.cpp
  dragmap.cpp
  check.cpp
  compare.cpp
  whatif.cpp
  maps.cpp
  duty.cpp
  life.cpp
  check_transmission.cpp
  optimise_transmission.cpp
  solve_records.cpp
  optimise.cpp
  sensitivity.cpp
  pareto.cpp
  sweep.cpp
  study.cpp
  assumptions.cpp
  window.cpp
  calibrate.cpp
  prices.cpp
)
target_include_directories(syncopt_app PUBLIC $<BUILD_INTERFACE:${SYNCOPT_BUILD_INCLUDE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(syncopt_app PUBLIC syncopt_spreadsheet syncopt_commands syncopt_study syncopt_report syncopt_cases syncopt_design syncopt_calibration syncopt_constraints syncopt_optim syncopt_model Threads::Threads
                                  PRIVATE $<BUILD_INTERFACE:syncopt_warnings>)

add_executable(syncopt main.cpp)
target_compile_definitions(syncopt PRIVATE SYNCOPT_VERSION="${PROJECT_VERSION}")
target_link_libraries(syncopt PRIVATE syncopt_app CLI11::CLI11 $<BUILD_INTERFACE:syncopt_warnings>)
