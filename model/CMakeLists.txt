add_library(syncopt_model
  oil.cpp
  synchroniser_laws.cpp
  cvode_integrator.cpp
  cvode_vector.cpp
  cvode_dense.cpp
  engagement.cpp
  drag_torque.cpp
  drag_components.cpp
  dct_drag.cpp
  drag_map.cpp
)
target_include_directories(syncopt_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(syncopt_model
  PUBLIC Eigen3::Eigen
  PRIVATE SUNDIALS::cvodes SUNDIALS::nvecserial
          syncopt_warnings)
