# Google Benchmark programs are declared with advat_bench() in the plugin folders they measure;
# train_bench measures whole trainings in every world, so it is declared here, after them all.
advat_bench(train_bench SOURCES train_bench.cc
            LIBS advat_a3c advat_gridworld advat_odeworld advat_rewards advat_opponents)
