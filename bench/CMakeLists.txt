add_executable(syncopt_bench engagement_bench.cpp drag_bench.cpp optimise_bench.cpp study_bench.cpp calibration_bench.cpp)
target_include_directories(syncopt_bench PRIVATE ${SYNCOPT_BUILD_INCLUDE_DIR})
target_compile_definitions(syncopt_bench PRIVATE SYNCOPT_CASES_DIR="${SYNCOPT_CASES_DIR}")
target_link_libraries(syncopt_bench PRIVATE syncopt_app benchmark::benchmark_main syncopt_warnings)
