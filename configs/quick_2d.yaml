# A short AD-VAT training on the 2D grid (a few minutes on 2 cores), then a test of the best
# tracker against the Nav and Ram targets on block and maze maps. The README's main job.
description: short AD-VAT run (PZR + tracker-aware target with TRP) on block maps
scenario: ../scenarios/grid_block_advat.yaml
learner:
  name: a3c
  workers: 2
  global_updates: 30000
validation:
  scenario: ../scenarios/grid_block_nav.yaml
  episodes: 50
  every: 5000
test:
  scenarios:
    - ../scenarios/grid_block_nav.yaml
    - ../scenarios/grid_maze_nav.yaml
    - ../scenarios/grid_block_ram.yaml
    - ../scenarios/grid_maze_ram.yaml
  episodes: 100
