# Reward shapes: pzr (paper eq. 5-6) and zero_sum.
advat_plugin(advat_rewards SOURCES rewards.cc)
advat_test(rewards_test SOURCES rewards_test.cc LIBS advat_rewards)
