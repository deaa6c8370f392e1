add_library(syncopt_model
  oil.cpp
  synchroniser_laws.cpp
  integrator.cpp
  cvode_vector.cpp
  cvode_dense.cpp
  engagement.cpp
  drag_torque.cpp
  drag_components.cpp
  dct_drag.cpp
  drag_map.cpp
  envelope_weights.cpp
  design_variables.cpp
)
target_include_directories(syncopt_model PUBLIC $<BUILD_INTERFACE:${SYNCOPT_BUILD_INCLUDE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(syncopt_model
  PRIVATE Eigen3::Eigen SUNDIALS::cvodes SUNDIALS::arkode SUNDIALS::nvecserial
          $<BUILD_INTERFACE:syncopt_warnings>)
