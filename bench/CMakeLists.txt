# Google Benchmark programs are declared with advat_bench() in the plugin folders they measure;
# train_bench measures whole trainings in every world, so it is declared here, after them all.
advat_bench(train_bench SOURCES train_bench.cc
            LIBS advat_a3c advat_a2c advat_gridworld advat_odeworld advat_rewards advat_opponents)
# The core's vector of episodes at B = 256 and 32, 1 vs 2 threads.
advat_bench(vector_env_bench SOURCES vector_env_bench.cc
            LIBS advat_gridworld advat_opponents advat_rewards)
