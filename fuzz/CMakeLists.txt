# libFuzzer targets (clang only; preset "fuzz", run by scripts/fuzz): the case loader on
# arbitrary file text, the `--set` parser on arbitrary override lines, the [envelope] section,
# the study's `--vary` parser, a study file's resume, a measured trace (calibration) and a
# logger's engagement counts (duty).
foreach(target case_text set_override envelope vary study_resume measured_trace engagement_counts)
  add_executable(fuzz_${target} ${target}_fuzzer.cpp)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${target} PRIVATE SYNCOPT_CASES_DIR="${SYNCOPT_CASES_DIR}")
  target_include_directories(fuzz_${target} PRIVATE ${SYNCOPT_BUILD_INCLUDE_DIR})
  target_link_libraries(fuzz_${target} PRIVATE syncopt_cases syncopt_design syncopt_study syncopt_calibration syncopt_duty syncopt_warnings)
endforeach()
