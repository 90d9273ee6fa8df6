# Does the batched learner learn as much per env step as A3C? AD-VAT on the 2D grid trained
# by a3c (configs/advat_2d.yaml, Hogwild workers), by a2c (configs/advat_2d_a2c.yaml, one
# synchronous step over 128 episodes) and by a2c's PPO (the same rollouts, 64 Adam steps
# each), 5 seeds each, all at the paper's ~3M env steps and validated every ~41k env steps
# against Nav on block maps. trials.csv / arms.csv compare steps_to_250, steps_to_300,
# auc_val_ar (over env steps) and best_val_ar; paired.csv the differences; the test settings
# are Table 1's against the scripted targets.
#   advat experiment configs/learners_2d.yaml --workers 2 --out runs/learners
description: a2c vs a3c on AD-VAT 2D, learning per env step
seeds: 5
runs:
  a3c: advat_2d.yaml
  a2c: advat_2d_a2c.yaml
  # PPO over the same rollouts, 4 epochs of 16 minibatches (64 Adam steps per rollout): the
  # shape that reached 300 soonest in configs/a2c_shapes_2d.yaml (B128-ppo4-M16, 3 seeds).
  a2c-ppo: {config: advat_2d_a2c.yaml,
            overrides: [learner.algorithm=ppo, learner.ppo_epochs=4, learner.ppo_minibatches=16]}
evaluate:
  episodes: 100
  settings:
    - {map: Block, target: Nav, scenario: ../scenarios/grid_block_nav.yaml}
    - {map: Block, target: Ram, scenario: ../scenarios/grid_block_ram.yaml}
    - {map: Maze, target: Nav, scenario: ../scenarios/grid_maze_nav.yaml}
    - {map: Maze, target: Ram, scenario: ../scenarios/grid_maze_ram.yaml}
