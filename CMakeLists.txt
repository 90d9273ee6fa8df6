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
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
add_compile_options(-Wall -Wextra -Wno-unused-parameter -fno-math-errno)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 at -O3 warns of overlapping copies inside std::string's operator+, falsely (GCC
  # bug 105329, fixed in GCC 13).
  add_compile_options(-Wno-restrict)
endif()
# Sanitizer builds (cmake/sanitize.cmake): -DADVAT_SANITIZE=address,undefined or =thread.
include(cmake/sanitize.cmake)
# libFuzzer targets (cmake/fuzz.cmake, tests/fuzz): -DADVAT_FUZZ=ON with clang.
include(cmake/fuzz.cmake)
# The instruction-set level (cmake/isa.cmake): the best one the compiler and this machine's
# CPU share (x86-64-v4 with AVX-512, else x86-64-v3 with AVX2 + FMA), or the one pinned with
# -DADVAT_ISA=x86-64-v3. Results are bit-identical for the same build, level and seed.
include(cmake/isa.cmake)

option(ADVAT_BUILD_TESTS "Build the tests" ON)
option(ADVAT_BUILD_BENCH "Build the benchmarks" ON)
# The Python package (docs/python.md), for /usr/bin/python3 unless Python3_EXECUTABLE says
# otherwise; on by default when pybind11 is installed.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python for the advat package")
endif()
find_package(Python3 COMPONENTS Interpreter Development)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(pybind11_FOUND)
  option(ADVAT_BUILD_PYTHON "Build the Python package advat" ON)
else()
  option(ADVAT_BUILD_PYTHON "Build the Python package advat" OFF)
endif()

find_package(PkgConfig REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PNG REQUIRED)
# SHA-256 of every plugin a scenario loads (resolved.yaml pins the bytes that ran).
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
# NLopt with its C++ API (Debian libnlopt-cxx-dev: nlopt.hpp and libnlopt_cxx), for the
# experiment layer only (lab/: tune.h and the meta-game solvers). Its sibling libnlopt-dev
# ships a CMake package of the same name for the C-only build; linking both would give two
# copies of every nlopt_* symbol, so pkg-config names the one that matches the header.
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt_cxx)

if(ADVAT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(ADVAT_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

include(GNUInstallDirs)
include(cmake/advat.cmake)

add_subdirectory(core)
add_subdirectory(plugins)
add_subdirectory(lab)
add_subdirectory(cli)
add_subdirectory(python)  # advat.results (the plots) always; the extension with ADVAT_BUILD_PYTHON

if(ADVAT_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(ADVAT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
include(cmake/sdk.cmake)  # install rules and the CMake package (after every target exists)
