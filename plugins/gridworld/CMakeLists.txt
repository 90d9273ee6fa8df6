# The paper's 2D grid world (plugins/gridworld/README.md), its tests and its benchmark.
advat_plugin(advat_gridworld SOURCES gridworld.cc maps.cc)

advat_test(gridworld_test SOURCES gridworld_test.cc LIBS advat_gridworld advat_rewards)

advat_bench(grid_bench SOURCES ${PROJECT_SOURCE_DIR}/bench/grid_bench.cc LIBS advat_gridworld)
