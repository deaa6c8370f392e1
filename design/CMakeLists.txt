add_library(syncopt_design
  variables.cpp
  envelope.cpp
  evaluation.cpp
  synchroniser_problem.cpp
  transmission_problem.cpp
  sensitivity.cpp
  pareto.cpp
  rounding.cpp
  gear_optimum.cpp
  nearest_fix.cpp
  drag_knobs.cpp
  assumption_screen.cpp
  window.cpp
  prices.cpp
)
target_include_directories(syncopt_design PUBLIC $<BUILD_INTERFACE:${SYNCOPT_BUILD_INCLUDE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Between constraints/ and apps/: the design problem knows the optimiser's interface, not its back ends.
target_link_libraries(syncopt_design PUBLIC syncopt_constraints syncopt_cases syncopt_model syncopt_optim PRIVATE $<BUILD_INTERFACE:syncopt_warnings>)
