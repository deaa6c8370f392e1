# Lining life: the cone stack's friction surfaces, their wear per joule, the axial wear reserve,
# km to wear-out over a duty, and the friction bodies' temperatures over repeated shifts
# (docs/model.md section 18).
add_library(syncopt_life
  wear.cpp
  ring_temperature.cpp
  burst.cpp
)
target_include_directories(syncopt_life PUBLIC $<BUILD_INTERFACE:${SYNCOPT_BUILD_INCLUDE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(syncopt_life PUBLIC syncopt_model PRIVATE $<BUILD_INTERFACE:syncopt_warnings>)
