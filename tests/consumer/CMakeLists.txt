# A project outside syncopt's tree that uses the installed package, as another tool would:
# scripts/package-test configures it against the install prefix.
cmake_minimum_required(VERSION 3.25)
project(syncopt_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(syncopt 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE syncopt::cases syncopt::model)
target_compile_definitions(consumer PRIVATE CONSUMER_CASES_DIR="${SYNCOPT_CASES_DIR}")
