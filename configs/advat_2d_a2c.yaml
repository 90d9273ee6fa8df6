# AD-VAT on the 2D grid trained by the synchronous batched learner a2c (plugins/a2c): the
# scenario, validation and tests of advat_2d.yaml. A global update is one rollout of
# num_envs x rollout_steps = 2560 env steps, so the paper's 3M env steps (150000 A3C updates
# of 20 steps) are ~1170 updates, validated every ~41k env steps as advat_2d.yaml. Short run:
#   advat train configs/advat_2d_a2c.yaml --budget 100 --out runs/advat_a2c
description: AD-VAT tracker and target trained together on block maps, batched (a2c)
scenario: ../scenarios/grid_block_advat.yaml
learner:
  name: a2c
  workers: 2
  num_envs: 128
  rollout_steps: 20
  global_updates: 1172
validation:
  scenario: ../scenarios/grid_block_nav.yaml   # paper: block maps, Nav target, greedy
  episodes: 100
  every: 16
test:
  scenarios:
    - ../scenarios/grid_block_nav.yaml
    - ../scenarios/grid_maze_nav.yaml
    - ../scenarios/grid_block_ram.yaml
    - ../scenarios/grid_maze_ram.yaml
  episodes: 100
