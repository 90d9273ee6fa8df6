add_library(advat_core SHARED
  src/build.cc
  src/error.cc
  src/rng.cc
  src/params.cc
  src/registry.cc
  src/plugin.cc
  src/match.cc
  src/csv.cc
  src/image.cc
  src/picture.cc
  src/text_table.cc
  src/config.cc
  src/evaluate.cc
  src/parallel.cc
  src/train_config.cc
  src/training_stop.cc
  src/training_session.cc
  src/vector_env.cc
)
target_include_directories(advat_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The public headers include yaml-cpp (config.h) and nothing else outside the standard
# library, so that is all an installed advat asks of a plugin's build (cmake/sdk.cmake).
# fmt and Eigen are handed on to in-tree code only, for convenience.
target_link_libraries(advat_core PUBLIC yaml-cpp Threads::Threads
                                        $<BUILD_INTERFACE:fmt::fmt> $<BUILD_INTERFACE:Eigen3::Eigen>
                                 PRIVATE PNG::PNG ${CMAKE_DL_LIBS} OpenSSL::Crypto)
# Which build made a run (resolved.yaml's build: block): the version, and the git commit,
# refreshed at every build rather than at configure time so that it cannot go stale.
set(advat_build_info_h ${CMAKE_CURRENT_BINARY_DIR}/generated/advat_build_info.h)
add_custom_target(advat_build_info
  COMMAND ${CMAKE_COMMAND} -DSRC_DIR=${PROJECT_SOURCE_DIR} -DOUT=${advat_build_info_h}
          -P ${PROJECT_SOURCE_DIR}/cmake/write_build_info.cmake
  BYPRODUCTS ${advat_build_info_h} VERBATIM)
add_dependencies(advat_core advat_build_info)
target_include_directories(advat_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(advat_core PRIVATE ADVAT_VERSION="${PROJECT_VERSION}")
# A shared library, so that a plugin loaded with dlopen finds every core symbol (and the one
# registry) whatever the executable itself happens to use.
set_target_properties(advat_core PROPERTIES OUTPUT_NAME advat)
