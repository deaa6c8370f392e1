find_package(NLopt 2.7 REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(Ceres 2.1 REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt>=3.11)

add_library(syncopt_optim
  recorder.cpp
  evaluation_log.cpp
  solve.cpp
  backends.cpp
  nlopt_backend.cpp
  ipopt_backend.cpp
  ceres_least_squares.cpp
)
target_include_directories(syncopt_optim PUBLIC $<BUILD_INTERFACE:${SYNCOPT_BUILD_INCLUDE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(syncopt_optim PUBLIC Eigen3::Eigen PRIVATE ${NLOPT_LIBRARIES} PkgConfig::IPOPT Ceres::ceres $<BUILD_INTERFACE:syncopt_warnings>)
