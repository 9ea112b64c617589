cmake_minimum_required(VERSION 3.20)
project(hydrobem VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(HYDROBEM_BUILD_TESTS "Build the test suite" ON)
option(HYDROBEM_BUILD_BENCH "Build the benchmark executables" ON)

# Debian 12 packages only; nothing is downloaded.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(NLopt 2.7 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(OpenMP REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)

add_subdirectory(lib)
add_subdirectory(apps)

if(HYDROBEM_BUILD_TESTS)
  find_package(Catch2 2.13 REQUIRED)
  include(CTest)
  include(Catch)
  add_subdirectory(tests)
endif()
