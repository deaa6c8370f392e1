add_library(syncopt_constraints
  cone_lock.cpp
  blocking.cpp
  drag_limits.cpp
  geometry.cpp
  package.cpp
  cone_pressure.cpp
  thermal.cpp
  lining.cpp
  alignment_bands.cpp
  assessment.cpp
  registry.cpp
)
target_include_directories(syncopt_constraints PUBLIC $<BUILD_INTERFACE:${SYNCOPT_BUILD_INCLUDE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(syncopt_constraints PUBLIC syncopt_model PRIVATE syncopt_life $<BUILD_INTERFACE:syncopt_warnings>)
