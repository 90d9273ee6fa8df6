# The core's vector of episodes (advat/vector_env.h) over the grid world and its scripted
# opponents: results independent of the thread count, auto-reset, concurrent callers.
advat_test(vector_env_test SOURCES vector_env_test.cc
           LIBS advat_gridworld advat_opponents advat_rewards)
