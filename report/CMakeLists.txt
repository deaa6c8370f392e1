# Figures and reports: gnuplot run without a shell (gnuplot.*), the interruption that cleans up
# after it (interrupt.*), the engagement, drag-map and dimensionless figures, check's report.
add_library(syncopt_report STATIC
  interrupt.cpp
  gnuplot.cpp
  engagement_report.cpp
  dimensionless_maps.cpp
  drag_figures.cpp
  gear_report.cpp
)
target_include_directories(syncopt_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(syncopt_report PUBLIC syncopt_design syncopt_constraints syncopt_cases syncopt_model Threads::Threads
                                     PRIVATE syncopt_warnings)
