add_executable(syncopt_tests
  case_loader_test.cpp
  cli_test.cpp
  oil_test.cpp
  engagement_test.cpp
  laws_test.cpp
  drag_test.cpp
  constraints_test.cpp
  optim_test.cpp
  optimise_test.cpp
  indexing_test.cpp
  hostile_input_test.cpp
  property_test.cpp
  batch_test.cpp
  design_test.cpp
  sensitivity_test.cpp
  pareto_test.cpp
  outputs_test.cpp
  figures_test.cpp
  cli_numbers_test.cpp
)
target_include_directories(syncopt_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(syncopt_tests PRIVATE
  SYNCOPT_CASES_DIR="${SYNCOPT_CASES_DIR}"
  SYNCOPT_EXE="$<TARGET_FILE:syncopt>")
target_link_libraries(syncopt_tests PRIVATE syncopt_app GTest::gtest_main syncopt_warnings)
add_dependencies(syncopt_tests syncopt)
gtest_discover_tests(syncopt_tests)
