add_library(syncopt_constraints
  design.cpp
  cone_lock.cpp
  blocking.cpp
  drag_limits.cpp
  geometry.cpp
  thermal.cpp
  assessment.cpp
  registry.cpp
)
target_include_directories(syncopt_constraints PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(syncopt_constraints PUBLIC syncopt_model PRIVATE syncopt_warnings)
