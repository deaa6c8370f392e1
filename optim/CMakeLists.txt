find_package(NLopt 2.7 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt>=3.11)

add_library(syncopt_optim
  recorder.cpp
  solve.cpp
  nlopt_backend.cpp
  ipopt_backend.cpp
)
target_include_directories(syncopt_optim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(syncopt_optim PRIVATE ${NLOPT_LIBRARIES} PkgConfig::IPOPT syncopt_warnings)
