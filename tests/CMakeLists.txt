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
  alignment_bands_test.cpp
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
  study_test.cpp
  reliability_test.cpp
  tables_test.cpp
  answers_test.cpp
  assumption_screen_test.cpp
  window_test.cpp
  prices_test.cpp
  integration_method_test.cpp
  readme_test.cpp
  calibration_test.cpp
  progress_test.cpp
  commands_test.cpp
  duty_test.cpp
  duty_load_test.cpp
  duty_counts_test.cpp
  lining_wear_test.cpp
  ring_temperature_test.cpp
  life_command_test.cpp
  case_apply_test.cpp
  fix_requirements_test.cpp
  drag_knobs_test.cpp
  lining_constraints_test.cpp
  transmission_check_test.cpp
  transmission_optimum_test.cpp
)
if(SYNCOPT_MPI)
  target_sources(syncopt_tests PRIVATE study_mpi_test.cpp)
  target_compile_definitions(syncopt_tests PRIVATE SYNCOPT_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
target_include_directories(syncopt_tests PRIVATE ${SYNCOPT_BUILD_INCLUDE_DIR})
target_compile_definitions(syncopt_tests PRIVATE
  SYNCOPT_CASES_DIR="${SYNCOPT_CASES_DIR}"
  SYNCOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SYNCOPT_EXE="$<TARGET_FILE:syncopt>")
target_link_libraries(syncopt_tests PRIVATE syncopt_app syncopt_duty syncopt_life GTest::gtest_main syncopt_warnings)
add_dependencies(syncopt_tests syncopt)
# Every GoogleTest suite carries one label (ctest -L LABEL), by its suite name; each label's
# filter leaves out the suites of the labels before it, so a test has exactly one. A library's
# suite carries its module's label (or unit, physics); `cli` lists the suites that run the
# syncopt binary (or test its exit-code mapping). `other` catches a suite not listed, and
# Labels.EverySuiteIsListed fails while it holds one. `./scripts/test --fast` runs `unit` and `physics`.
set(syncopt_test_labels
  "physics=LiningWear.*:RingTemperature.*:Oil.*:IntegrationMethods.*:Laws.*:Engagement.*:EngagementCrossing.*:Indexing*:Unblocking*:Engagement/Outcomes.*:Bearings.*:Churning.*:Clutch.*:Couette.*:Dct.*:Drag.*:DragMap.*:ShiftDrag.*:Windage.*:ConeLock.*:Blocking.*:Geometry.*:Package.*:ConePressure.*:Thermal.*:Constraints.*:Assessment.*:AlignmentBands.*"
  "unit=CaseEdit.*:DesignVariableTable.*:EvaluationLog.*:TypedOptions.*:CaseRelations.*:ReportDocument.*:BackendTable.*:CaseLoader.*:Synchronisers.*:CliNumbers.*:StudyRandom.*:StudySampler.*:StudyStatistics.*:*AnalyticProblems*:Envelope.*:EnvelopeInput.*:DesignEvaluator.*:Registry.*:Sensitivity.*:EnvelopeWeights.*:CaseEquivalence.*:Optim.*:CaseWriter.*:Sha256.*:FigureLayout.*:ParetoFront.*:ProgressLine.*"
  "property=Properties.*:Robustness.*"
  "mpi=StudyMpi.*:StudyMpiFingerprint.*"
  "optimise=LiningConstraints.*:DefaultGear.*:TransmissionProblem.*:Optimise.*:Pareto.*:*RobustGear4*:Prices.*"
  "calibration=Calibration.*:CalibrationInput.*"
  "design=AssumptionScreen.*:DesignWindow.*:SmallestFix.*:SmallestFixSearch.*:FixRequirements.*:DragKnobs.*"
  "study=StudyFile.*"
  "duty=DutyCycle.*:DutyLoad.*:DutyCounts.*"
  "commands=WhatifCommand.*:SweepCommand.*:CheckCommand.*:SensitivityCommand.*:WindowCommand.*:ParetoCommand.*:DragMapCommand.*:SimulateCommand.*:CompareCommand.*:PricesCommand.*:AssumptionsCommand.*:BatchCommand.*:MapsCommand.*:CalibrateCommand.*:StudyAsALibraryCall.*:FrontEnds.*:Cancellation.*:DutyCommand.*:TransmissionCheck.*:LifeCommand.*:CaseApply.*"
  "cli=DragKnobsCli.*:FixRequirementsCli.*:CaseApplyCli.*:AssumptionsCli.*:DutyCli.*:LifeCli.*:TransmissionCli.*:Batch.*:*/Hostile.*:CaseCheck/BadInputTest.*:CheckCompare.*:CheckScope.*:Cli.*:CliHelp.*:DataContract.*:ExitCodes.*:Figures.*:HostileEnvironment.*:HostileFiles.*:HostileInjection.*:HostileInterrupt.*:HostileLengths.*:HostileOutput.*:Interruption.*:OptimiseCli.*:OptimiseHeadline.*:Outputs.*:ParetoCli.*:ParetoTradeOff.*:Progress.*:Provenance.*:Readme.*:ResultDirectory.*:SensitivityCli.*:SmallestFixCli.*:StudyCommand.*:StudyResume.*:StudyRows.*:ThreadRefusal.*:UnitPlausibility.*:WindowCli.*"
  "other=*")
set(syncopt_earlier_filters "")
foreach(entry IN LISTS syncopt_test_labels)
  string(REGEX MATCH "^[^=]+" label "${entry}")
  string(REGEX REPLACE "^[^=]+=" "" filter "${entry}")
  set(full "${filter}")
  if(syncopt_earlier_filters)
    set(full "${filter}-${syncopt_earlier_filters}")
    set(syncopt_earlier_filters "${syncopt_earlier_filters}:${filter}")
  else()
    set(syncopt_earlier_filters "${filter}")
  endif()
  gtest_discover_tests(syncopt_tests TEST_FILTER "${full}" PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endforeach()

add_test(NAME Labels.EverySuiteIsListed COMMAND ${CMAKE_CTEST_COMMAND} --test-dir ${CMAKE_BINARY_DIR} -N -L ^other$)
set_tests_properties(Labels.EverySuiteIsListed PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "Total Tests: 0\n")

# The report in a real browser (headless Chromium, network blocked): scripts/install-deps
# installs chromium; without it the test reports itself skipped (exit 77). Its screenshots and
# PDF stay in build/<preset>/browser_test for a person to look at.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME Browser.ReportInHeadlessChromium
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/browser/report_in_browser.py
                 --syncopt $<TARGET_FILE:syncopt> --case ${SYNCOPT_CASES_DIR}/dct6.toml --out ${CMAKE_BINARY_DIR}/browser_test)
set_tests_properties(Browser.ReportInHeadlessChromium PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS browser)
add_test(NAME Browser.TransmissionReportInHeadlessChromium
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/browser/report_in_browser.py
                 --syncopt $<TARGET_FILE:syncopt> --case ${SYNCOPT_CASES_DIR}/dct6.toml --cycle ${SYNCOPT_CASES_DIR}/cycles/example_cycle.csv
                 --out ${CMAKE_BINARY_DIR}/browser_test_transmission)
set_tests_properties(Browser.TransmissionReportInHeadlessChromium PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS browser)
add_test(NAME Browser.OneGearReportInHeadlessChromium
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/browser/report_in_browser.py
                 --syncopt $<TARGET_FILE:syncopt> --case ${SYNCOPT_CASES_DIR}/dct6.toml --gear 4 --out ${CMAKE_BINARY_DIR}/browser_test_one_gear)
set_tests_properties(Browser.OneGearReportInHeadlessChromium PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS browser)
add_test(NAME Browser.ComparePageInHeadlessChromium
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/browser/report_in_browser.py
                 --syncopt $<TARGET_FILE:syncopt> --case ${SYNCOPT_CASES_DIR}/dct6.toml --compare-set gears.4.chamfer.angle_deg=55.81
                 --out ${CMAKE_BINARY_DIR}/browser_test_compare)
set_tests_properties(Browser.ComparePageInHeadlessChromium PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS browser)

# The Python module against the CLI (tests/python): built when pybind11 is found.
if(TARGET syncopt_python)
  add_test(NAME Python.ModuleAgainstTheCli COMMAND Python3::Interpreter -m unittest -v test_syncopt
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(Python.ModuleAgainstTheCli PROPERTIES TIMEOUT 600 LABELS python ENVIRONMENT
                       "PYTHONPATH=${SYNCOPT_PYTHON_MODULE_DIR};SYNCOPT_EXE=$<TARGET_FILE:syncopt>;SYNCOPT_TEST_CASES_DIR=${SYNCOPT_CASES_DIR}")
  add_dependencies(syncopt_tests syncopt_python)
endif()
