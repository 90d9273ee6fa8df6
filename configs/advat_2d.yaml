# AD-VAT on the 2D grid with the paper's budget (section 4.3). Short run:
#   advat train configs/advat_2d.yaml --budget 20000 --workers 2 --out runs/advat
description: AD-VAT tracker and target trained together on block maps
scenario: ../scenarios/grid_block_advat.yaml
learner:
  name: a3c
  workers: 16
  global_updates: 150000
validation:
  scenario: ../scenarios/grid_block_nav.yaml   # paper: block maps, Nav target, greedy
  episodes: 100
  every: 2000
test:
  scenarios:
    - ../scenarios/grid_block_nav.yaml
    - ../scenarios/grid_maze_nav.yaml
    - ../scenarios/grid_block_ram.yaml
    - ../scenarios/grid_maze_ram.yaml
  episodes: 100
