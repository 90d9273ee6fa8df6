# One folder per plugin family; each declares itself with advat_plugin() and its tests
# with advat_test().
add_subdirectory(rewards)
add_subdirectory(opponents)
add_subdirectory(gridworld)
add_subdirectory(a3c)
add_subdirectory(a2c)
add_subdirectory(odeworld)
