add_executable(syncopt
  main.cpp
  cli_common.cpp
  case_check.cpp
  simulate.cpp
  dragmap.cpp
  check.cpp
  whatif.cpp
  maps.cpp
  gear_report.cpp
  dimensionless_maps.cpp
  engagement_report.cpp
)
target_include_directories(syncopt PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(syncopt PRIVATE SYNCOPT_VERSION="${PROJECT_VERSION}")
target_link_libraries(syncopt PRIVATE syncopt_cases syncopt_constraints syncopt_model CLI11::CLI11 syncopt_warnings)
