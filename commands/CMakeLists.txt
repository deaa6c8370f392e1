# One library function per command (issue 37): typed options that check themselves, a typed
# result, the run's threads, cancellation and progress; apps/ and python/ translate words and
# render.
add_library(syncopt_commands
  gears.cpp
  option_rules.cpp
  whatif.cpp
  sweep.cpp
  check.cpp
  feasibility.cpp
  sensitivity.cpp
  window.cpp
  pareto.cpp
  drag_map.cpp
  simulate.cpp
  compare.cpp
  prices.cpp
  assumptions.cpp
  simulate_batch.cpp
  maps.cpp
  calibrate.cpp
  study.cpp
  duty.cpp
  transmission_check.cpp
  transmission_optimum.cpp
  life.cpp
  case_apply.cpp
  answer_sets.cpp
)
target_include_directories(syncopt_commands PUBLIC $<BUILD_INTERFACE:${SYNCOPT_BUILD_INCLUDE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(syncopt_commands PUBLIC syncopt_duty syncopt_life syncopt_calibration syncopt_study syncopt_design syncopt_constraints syncopt_cases syncopt_model Threads::Threads
                                       PRIVATE tomlplusplus::tomlplusplus $<BUILD_INTERFACE:syncopt_warnings>)
