# The paper's 2D grid world (plugins/gridworld/README.md), its tests and its benchmark.
advat_plugin(advat_gridworld SOURCES gridworld.cc maps.cc)

# Prefer the real PZR reward for the conformance runs when the rewards plugin exists.
set(gridworld_test_libs advat_gridworld)
if(TARGET advat_rewards)
  list(APPEND gridworld_test_libs advat_rewards)
endif()
advat_test(gridworld_test SOURCES gridworld_test.cc LIBS ${gridworld_test_libs})

advat_bench(grid_bench SOURCES ${PROJECT_SOURCE_DIR}/bench/grid_bench.cc LIBS advat_gridworld)
