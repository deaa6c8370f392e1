# libFuzzer targets (clang only; preset "fuzz", run by scripts/fuzz): the case loader on
# arbitrary file text, the `--set` parser on arbitrary override lines, the [envelope] section,
# the study's `--vary` parser, a study file's resume, a measured trace (calibration) and a
# logger's engagement counts (duty).
# The preset builds `syncopt_fuzzers` and scripts/fuzz runs the targets named in fuzz_targets.txt,
# so a target added to this one list is built and run.
set(SYNCOPT_FUZZ_TARGETS case_text set_override envelope vary study_resume measured_trace engagement_counts)
add_custom_target(syncopt_fuzzers)
string(REPLACE ";" "\n" fuzz_target_lines "${SYNCOPT_FUZZ_TARGETS}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/fuzz_targets.txt "${fuzz_target_lines}\n")
foreach(target ${SYNCOPT_FUZZ_TARGETS})
  add_executable(fuzz_${target} ${target}_fuzzer.cpp)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${target} PRIVATE SYNCOPT_CASES_DIR="${SYNCOPT_CASES_DIR}")
  target_include_directories(fuzz_${target} PRIVATE ${SYNCOPT_BUILD_INCLUDE_DIR})
  target_link_libraries(fuzz_${target} PRIVATE syncopt_cases syncopt_design syncopt_study syncopt_calibration syncopt_duty syncopt_warnings)
  add_dependencies(syncopt_fuzzers fuzz_${target})
endforeach()
