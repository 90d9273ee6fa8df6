# An advat plugin built out of tree, against an installed advat (docs/plugins.md):
#   cmake --install <advat build> --prefix $HOME/advat           # once, from advat's tree
#   cmake -S examples/plugin -B build-example -DCMAKE_PREFIX_PATH=$HOME/advat
#   cmake --build build-example -j2      # -> build-example/example_plugin.so, open_field.yaml
#   ctest --test-dir build-example       # the conformance harness on open_field, one eval
#   $HOME/advat/bin/advat eval build-example/open_field.yaml --episodes 3 --out /tmp/ex
cmake_minimum_required(VERSION 3.22)
project(advat_example_plugin CXX)

find_package(advat 0.1 REQUIRED)

# The plugin: a MODULE library (loaded with dlopen, never linked against). advat::sdk brings
# the headers, C++20 and libadvat, which the loading advat process already has.
add_library(example_plugin MODULE example_plugin.cc)
target_link_libraries(example_plugin PRIVATE advat::sdk)
set_target_properties(example_plugin PROPERTIES PREFIX "" CXX_EXTENSIONS OFF
                                                LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The scenario names the plugin by a path relative to itself, so it sits next to the .so.
configure_file(open_field.yaml ${PROJECT_BINARY_DIR}/open_field.yaml COPYONLY)

# For advat's own SDK test only (tests/sdk/): a nonzero offset builds a plugin that reports
# API version kPluginApiVersion + offset, which the loader must refuse.
set(ADVAT_EXAMPLE_API_VERSION_OFFSET 0 CACHE STRING "added to the API version the plugin reports")
if(NOT ADVAT_EXAMPLE_API_VERSION_OFFSET EQUAL 0)
  target_compile_definitions(example_plugin PRIVATE
      "ADVAT_PLUGIN_API_VERSION=(::advat::kPluginApiVersion+${ADVAT_EXAMPLE_API_VERSION_OFFSET})")
  return()  # nothing could load it, so there is nothing to test
endif()

# Tests: the installed conformance harness (advat::conformance needs an advat built with
# tests) and one evaluation by the installed advat program.
enable_testing()
if(TARGET advat::conformance)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(example_plugin_test example_plugin_test.cc)
  target_link_libraries(example_plugin_test PRIVATE advat::sdk advat::conformance GTest::gtest_main)
  target_compile_definitions(example_plugin_test PRIVATE
                             EXAMPLE_PLUGIN="$<TARGET_FILE:example_plugin>"
                             EXAMPLE_SCENARIO="${PROJECT_BINARY_DIR}/open_field.yaml")
  add_dependencies(example_plugin_test example_plugin)
  gtest_discover_tests(example_plugin_test DISCOVERY_TIMEOUT 60)
else()
  message(STATUS "advat::conformance not installed (advat built without tests): no conformance test")
endif()
add_test(NAME example_eval
         COMMAND advat::advat eval ${PROJECT_BINARY_DIR}/open_field.yaml --episodes 2
                 --out ${PROJECT_BINARY_DIR}/example_eval)
