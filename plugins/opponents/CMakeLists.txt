# Scripted policies: random, still, rambler, navigator, oracle; the A* they plan with; and
# mixture, a mixed strategy over any policies.
advat_plugin(advat_opponents SOURCES astar.cc opponents.cc mixture.cc)
advat_test(opponents_test SOURCES opponents_test.cc LIBS advat_opponents)
# On the real 2D world through the registry and Match (gridworld is a sibling plugin).
advat_test(opponents_gridworld_test SOURCES opponents_gridworld_test.cc
           LIBS advat_opponents advat_rewards advat_gridworld)
# The `code` profile against the reference code's statistics (reads scenarios/).
advat_test(fidelity_test SOURCES fidelity_test.cc
           LIBS advat_opponents advat_rewards advat_gridworld)
# mixture through scenarios, the game loop and evaluate() (eval.csv is held to docs/csv.md).
advat_test(mixture_test SOURCES mixture_test.cc
           LIBS advat_opponents advat_rewards advat_gridworld)
