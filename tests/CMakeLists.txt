# Shared test support: the world conformance harness every world must pass.
add_library(advat_testing STATIC world_conformance.cc allocation_counter.cc)
target_link_libraries(advat_testing PUBLIC advat_core GTest::gtest)
target_include_directories(advat_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# Each subfolder (core, config, e2e, ...) declares its own tests.
file(GLOB advat_test_dirs RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(f IN LISTS advat_test_dirs)
  get_filename_component(d ${f} DIRECTORY)
  add_subdirectory(${d})
endforeach()
