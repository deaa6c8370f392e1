add_library(syncopt_study
  random.cpp
  sampling.cpp
  statistics.cpp
  runner.cpp
)
target_include_directories(syncopt_study PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/syncopt>)
# Between cases/ and apps/: samples a case's uncertain keys through the schema and runs the engagements.
target_link_libraries(syncopt_study PUBLIC syncopt_constraints syncopt_cases syncopt_model Threads::Threads PRIVATE $<BUILD_INTERFACE:syncopt_warnings>)
