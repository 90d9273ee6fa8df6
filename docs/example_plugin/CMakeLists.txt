# Standalone build of the example plugin (docs/plugins.md). From anywhere:
#   cmake -S docs/example_plugin -B /tmp/example_plugin_build -DCMAKE_BUILD_TYPE=Release
#   cmake --build /tmp/example_plugin_build      # -> /tmp/example_plugin_build/example_plugin.so
# The plugin links nothing of advat: the core symbols it uses resolve from the advat process
# that loads it. It only needs advat's headers, the same ones the advat binary was built from.
cmake_minimum_required(VERSION 3.22)
project(advat_example_plugin CXX)
set(ADVAT_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../.. CACHE PATH "advat source tree")
add_library(example_plugin MODULE example_plugin.cc)
target_include_directories(example_plugin PRIVATE ${ADVAT_DIR}/core/include)
target_compile_features(example_plugin PRIVATE cxx_std_20)
set_target_properties(example_plugin PROPERTIES PREFIX "" CXX_EXTENSIONS OFF)
