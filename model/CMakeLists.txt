add_library(syncopt_model
  oil.cpp
)
target_include_directories(syncopt_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(syncopt_model
  PUBLIC Eigen3::Eigen
  PRIVATE syncopt_warnings)
