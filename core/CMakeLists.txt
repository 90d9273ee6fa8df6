add_library(advat_core STATIC
  src/error.cc
  src/rng.cc
  src/params.cc
  src/registry.cc
  src/plugin.cc
  src/match.cc
  src/csv.cc
  src/image.cc
  src/config.cc
)
target_include_directories(advat_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(advat_core PUBLIC yaml-cpp fmt::fmt Eigen3::Eigen Threads::Threads
                      PRIVATE PNG::PNG ${CMAKE_DL_LIBS})
# Plugins loaded with dlopen resolve advat symbols against the executable.
target_link_options(advat_core INTERFACE -rdynamic)
