# Helpers shared by every folder.

# advat_plugin(NAME SOURCES ... [LIBS ...]): an OBJECT library, so that the static
# registrars in its .cc files are always linked into whatever uses it.
function(advat_plugin name)
  cmake_parse_arguments(P "" "" "SOURCES;LIBS" ${ARGN})
  add_library(${name} OBJECT ${P_SOURCES})
  target_link_libraries(${name} PUBLIC advat_core ${P_LIBS})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/plugins)
  set_property(GLOBAL APPEND PROPERTY ADVAT_PLUGINS ${name})
endfunction()

# advat_test(NAME SOURCES ... [LIBS ...]): a GoogleTest binary registered with ctest,
# run from the source root so tests can read scenarios/ by relative path.
function(advat_test name)
  if(NOT ADVAT_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} advat_core advat::conformance GTest::gtest_main)
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "ADVAT_BUILD_DIR=${PROJECT_BINARY_DIR}")
endfunction()

# All in-tree plugins, for executables that want every registered name. Call from a
# directory processed after plugins/.
function(advat_link_all_plugins target)
  get_property(plugins GLOBAL PROPERTY ADVAT_PLUGINS)
  target_link_libraries(${target} PRIVATE ${plugins})
endfunction()

# advat_bench(NAME SOURCES ... [LIBS ...]): a Google Benchmark program (sources live in bench/).
function(advat_bench name)
  if(NOT ADVAT_BUILD_BENCH)
    return()
  endif()
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_LIBS} advat_core benchmark::benchmark)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endfunction()

# Test plugins: shared libraries that link nothing of advat; they resolve core symbols from
# the test executable (advat_core exports them with -rdynamic).
function(advat_test_plugin name)
  cmake_parse_arguments(P "" "" "SOURCES;DEFINES" ${ARGN})
  add_library(${name} SHARED ${P_SOURCES})
  target_include_directories(${name} PRIVATE
                             $<TARGET_PROPERTY:advat_core,INTERFACE_INCLUDE_DIRECTORIES>)
  target_compile_definitions(${name} PRIVATE ${P_DEFINES})
  set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY
                                           ${CMAKE_CURRENT_BINARY_DIR}/plugins)
  target_compile_features(${name} PRIVATE cxx_std_20)
endfunction()
