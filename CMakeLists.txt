cmake_minimum_required(VERSION 3.22)
project(advat VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The instruction set is fixed (x86-64-v3: AVX2 + FMA, on every machine this project runs
# on), not -march=native, so that a given build gives the same numbers on any machine.
option(ADVAT_PORTABLE "Build for baseline x86-64 (SSE2) instead of x86-64-v3" OFF)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
add_compile_options(-Wall -Wextra -Wno-unused-parameter -fno-math-errno)
if(NOT ADVAT_PORTABLE AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  add_compile_options(-march=x86-64-v3)
endif()

option(ADVAT_BUILD_TESTS "Build the tests" ON)
option(ADVAT_BUILD_BENCH "Build the benchmarks" ON)

find_package(PkgConfig REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PNG REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(NLopt REQUIRED)  # plugins/analysis: meta-game Nash equilibria

if(ADVAT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(ADVAT_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

include(cmake/advat.cmake)

add_subdirectory(core)
add_subdirectory(plugins)
add_subdirectory(cli)

if(ADVAT_BUILD_TESTS)
  add_subdirectory(tests)
  if(EXISTS ${PROJECT_SOURCE_DIR}/notebooks_export/CMakeLists.txt)
    add_subdirectory(notebooks_export)  # Python tests of the CSV -> plot/notebook exporter
  endif()
endif()
if(ADVAT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
