find_package(NLopt 2.7 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt>=3.11)

add_library(syncopt_optim
  recorder.cpp
  solve.cpp
  backends.cpp
  nlopt_backend.cpp
  ipopt_backend.cpp
)
target_include_directories(syncopt_optim PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/syncopt>)
target_link_libraries(syncopt_optim PRIVATE ${NLOPT_LIBRARIES} PkgConfig::IPOPT $<BUILD_INTERFACE:syncopt_warnings>)
