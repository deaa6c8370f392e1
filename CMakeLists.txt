cmake_minimum_required(VERSION 3.25)
project(syncopt VERSION 0.1.0 DESCRIPTION "Synchroniser design optimisation for wet DCTs" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SYNCOPT_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SYNCOPT_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(SYNCOPT_BUILD_FUZZERS "Build the libFuzzer targets (clang; preset fuzz)" OFF)
option(SYNCOPT_BUILD_PYTHON "Build the Python module (needs pybind11)" ON)
option(SYNCOPT_MPI "Build `syncopt study` for MPI (Open MPI): mpirun -n N shares the samples out" OFF)

# Third-party packages, all from Debian 12 (scripts/install-deps installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# SUNDIALS: the optimised build scripts/build-sundials makes from Debian's source package where it
# is (Debian's binary is built without optimisation), Debian's otherwise; SUNDIALS_ROOT overrides.
set(syncopt_sundials_version "6.4.1+dfsg1-3")
set(syncopt_sundials_prefixes "/opt/syncopt-deps/sundials-${syncopt_sundials_version}"
                              "${PROJECT_SOURCE_DIR}/build/deps/sundials-${syncopt_sundials_version}")
if(DEFINED ENV{SYNCOPT_DEPS_PREFIX})
  list(PREPEND syncopt_sundials_prefixes "$ENV{SYNCOPT_DEPS_PREFIX}/sundials-${syncopt_sundials_version}")
endif()
if(NOT SUNDIALS_ROOT AND NOT DEFINED ENV{SUNDIALS_ROOT})
  foreach(prefix IN LISTS syncopt_sundials_prefixes)
    if(EXISTS "${prefix}/.syncopt-built")
      set(SUNDIALS_ROOT "${prefix}")
      string(FIND "${SUNDIALS_DIR}" "${prefix}" at)
      if(SUNDIALS_DIR AND NOT at EQUAL 0) # found elsewhere by an earlier configure
        unset(SUNDIALS_DIR CACHE)
      endif()
      break()
    endif()
  endforeach()
endif()
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvodes arkode nvecserial sunmatrixdense sunlinsoldense)
string(FIND "${SUNDIALS_DIR}" "${SUNDIALS_ROOT}" at)
set(SYNCOPT_SUNDIALS_ROOT "") # for the installed package's config
if(SUNDIALS_ROOT AND at EQUAL 0)
  set(SYNCOPT_SUNDIALS_ROOT "${SUNDIALS_ROOT}")
  message(STATUS "SUNDIALS ${SUNDIALS_VERSION}: the optimised static build in ${SUNDIALS_ROOT}")
else()
  message(STATUS "SUNDIALS ${SUNDIALS_VERSION}: ${SUNDIALS_DIR} (Debian's is built without optimisation: scripts/build-sundials)")
endif()
find_package(tomlplusplus 3.3 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(Threads REQUIRED)
# Python (the module, its tests, the browser test): Debian's interpreter by default, whose
# dist-packages has numpy and takes the installed module, not whichever python3 is first on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python 3 interpreter")
endif()

include(GNUInstallDirs)
# Static libraries that a Python module or another shared object may link.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# Project code is warning-clean. Warnings become errors only where we choose it: the presets set
# CMAKE_COMPILE_WARNING_AS_ERROR (dev and CI); a plain `cmake -B build` does not, so a compiler's
# false positive (GCC 12's -Wrestrict inside libstdc++) cannot break a user's build. Third-party
# headers come in as SYSTEM includes through their imported targets.
add_library(syncopt_warnings INTERFACE)
target_compile_options(syncopt_warnings INTERFACE -Wall -Wextra -Wpedantic)

# Where the bundled cases live: in the source tree for a build, under share/syncopt/cases once
# installed (the binary looks there relative to itself first: cases/case_loader.cpp).
set(SYNCOPT_CASES_DIR "${CMAKE_CURRENT_SOURCE_DIR}/cases")
set(SYNCOPT_INSTALL_CASES_DIR "${CMAKE_INSTALL_DATADIR}/syncopt/cases")

# Every source, like a consumer of the installed package, includes the project's headers as
# "syncopt/model/engagement.hpp": a module's generic name (model/, report/) cannot collide with
# another library's in a consumer's include path. In the build tree syncopt/ is the source root.
set(SYNCOPT_BUILD_INCLUDE_DIR "${PROJECT_BINARY_DIR}/include")
file(MAKE_DIRECTORY "${SYNCOPT_BUILD_INCLUDE_DIR}")
file(CREATE_LINK "${PROJECT_SOURCE_DIR}" "${SYNCOPT_BUILD_INCLUDE_DIR}/syncopt" SYMBOLIC)

# Dependency rule (docs/architecture.md): model <- constraints <- design <- report <- apps, model <-
# cases <- design, optim <- design; the model links no solver library other than its integrator, optim knows no
# synchroniser. Each module links only what the rule allows, so a wrong include fails to link.
add_subdirectory(model)
add_subdirectory(constraints)
add_subdirectory(optim)
add_subdirectory(cases)
add_subdirectory(design)
add_subdirectory(calibration)
add_subdirectory(duty)
add_subdirectory(life)
add_subdirectory(commands)
add_subdirectory(report)
add_subdirectory(study)
add_subdirectory(spreadsheet)
add_subdirectory(apps)
if(SYNCOPT_BUILD_PYTHON)
  add_subdirectory(python)
endif()

include(cmake/install.cmake)

if(SYNCOPT_BUILD_TESTS)
  find_package(GTest 1.12 REQUIRED)
  include(GoogleTest)
  enable_testing()
  set(CMAKE_GTEST_DISCOVER_TESTS_DISCOVERY_MODE PRE_TEST)
  add_subdirectory(tests)
endif()

if(SYNCOPT_BUILD_BENCH)
  find_package(benchmark 1.7 REQUIRED)
  add_subdirectory(bench)
endif()

if(SYNCOPT_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
