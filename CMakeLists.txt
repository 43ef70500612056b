cmake_minimum_required(VERSION 3.25)
project(dynderiv VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(DYNDERIV_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(DYNDERIV_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(DYNDERIV_FUZZ "Build the fuzz targets with libFuzzer (clang)" OFF)
option(DYNDERIV_BUILD_TESTS "Build tests and benchmarks" ON)

include(cmake/DynderivOptions.cmake)

find_package(Threads REQUIRED)
find_package(OpenMP REQUIRED)
find_package(absl CONFIG REQUIRED)
find_package(Protobuf REQUIRED)
find_package(gRPC CONFIG REQUIRED)
find_package(Eigen3 3.4 CONFIG REQUIRED)
find_package(nlohmann_json 3.11 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
# Debian's libcgns-dev ships neither a CMake package nor a pkg-config file.
find_path(CGNS_INCLUDE_DIR cgnslib.h REQUIRED)
find_library(CGNS_LIBRARY cgns REQUIRED)

add_subdirectory(proto)
add_subdirectory(solver)
add_subdirectory(server)
add_subdirectory(client)

if(DYNDERIV_BUILD_TESTS)
  enable_testing()
  find_package(GTest CONFIG REQUIRED)
  find_package(benchmark CONFIG REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
