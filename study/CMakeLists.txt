add_library(syncopt_study
  random.cpp
  sampling.cpp
  statistics.cpp
  runner.cpp
)
target_include_directories(syncopt_study PUBLIC $<BUILD_INTERFACE:${SYNCOPT_BUILD_INCLUDE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Between cases/ and apps/: samples a case's uncertain keys through the schema and runs the engagements.
target_link_libraries(syncopt_study PUBLIC syncopt_constraints syncopt_cases syncopt_model Threads::Threads PRIVATE $<BUILD_INTERFACE:syncopt_warnings>)

# The MPI build (`-DSYNCOPT_MPI=ON`): `mpirun -n N syncopt study ...` shares the samples out.
if(SYNCOPT_MPI)
  set(MPI_CXX_SKIP_MPICXX ON) # the C API only: MPI's C++ bindings are deprecated
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_sources(syncopt_study PRIVATE mpi.cpp)
  target_link_libraries(syncopt_study PUBLIC MPI::MPI_CXX)
  target_compile_definitions(syncopt_study PUBLIC SYNCOPT_MPI=1)
endif()
