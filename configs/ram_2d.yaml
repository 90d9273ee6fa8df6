# Baseline of Table 1: a tracker trained against the scripted Rambler target, paper budget.
#   advat train configs/ram_2d.yaml --budget 20000 --workers 2 --out runs/ram
description: tracker trained against the Rambler target on block maps
scenario: ../scenarios/grid_block_train_ram.yaml
learner:
  name: a3c
  workers: 16
  global_updates: 150000
validation:
  scenario: ../scenarios/grid_block_nav.yaml
  episodes: 100
  every: 2000
