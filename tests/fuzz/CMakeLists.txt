# libFuzzer targets (docs/testing.md "Fuzzing"), only with -DADVAT_FUZZ=ON (cmake/fuzz.cmake).
# Each links only what it reads with: the core, the lab, and the plugins its scenarios use
# (the 2D grid world, rewards, opponents, A3C; not the ODE world). Seed corpora are in
# corpus/<name>/.
if(NOT ADVAT_FUZZ)
  return()
endif()

function(advat_fuzz name)
  cmake_parse_arguments(F "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE advat_core ${F_LIBS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE ADVAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  set_property(GLOBAL APPEND PROPERTY ADVAT_FUZZ_TARGETS ${name})
endfunction()

set(scenario_plugins advat_gridworld advat_rewards advat_opponents advat_a3c)
advat_fuzz(scenario_fuzz LIBS ${scenario_plugins})
advat_fuzz(checkpoint_fuzz LIBS ${scenario_plugins})
advat_fuzz(netspec_fuzz LIBS advat_nn)
advat_fuzz(plugin_info_fuzz)
advat_fuzz(csv_fuzz LIBS advat_lab)
advat_fuzz(config_fuzz LIBS advat_lab ${scenario_plugins} advat_a2c)
