# The synchronous batched learner `a2c` (README.md): the core's VectorEnv, the batched
# networks of a3c/nn, a3c's loss, agents, checkpoints and learner_common.
advat_plugin(advat_a2c SOURCES learner.cc LIBS advat_nn)

advat_test(a2c_test SOURCES a2c_test.cc
           LIBS advat_a2c advat_a3c advat_gridworld advat_rewards advat_opponents)
