# NLopt's C++ API (Debian libnlopt-cxx-dev) for advat/tune.h.
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt_cxx)
add_library(advat_core SHARED
  src/error.cc
  src/rng.cc
  src/params.cc
  src/registry.cc
  src/plugin.cc
  src/match.cc
  src/csv.cc
  src/image.cc
  src/config.cc
  src/evaluate.cc
  src/train_config.cc
  src/training_stop.cc
  src/stats.cc
  src/tune.cc
)
target_include_directories(advat_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(advat_core PUBLIC yaml-cpp fmt::fmt Eigen3::Eigen Threads::Threads
                      PRIVATE PNG::PNG ${CMAKE_DL_LIBS} PkgConfig::NLOPT)
# A shared library, so that a plugin loaded with dlopen finds every core symbol (and the one
# registry) whatever the executable itself happens to use.
set_target_properties(advat_core PROPERTIES OUTPUT_NAME advat)
