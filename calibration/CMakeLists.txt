add_library(syncopt_calibration
  measured_trace.cpp
  manifest.cpp
  calibration.cpp
  synthetic_trace.cpp
)
target_include_directories(syncopt_calibration PUBLIC $<BUILD_INTERFACE:${SYNCOPT_BUILD_INCLUDE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Between cases/ and apps/: fitting case values knows the model and the least-squares interface, not its solver.
target_link_libraries(syncopt_calibration PUBLIC syncopt_cases syncopt_model syncopt_optim PRIVATE tomlplusplus::tomlplusplus $<BUILD_INTERFACE:syncopt_warnings>)
