# Cross-play of scripted agents (runs without training): every tracker against every target
# on block and maze maps, 50 episodes per cell with common random numbers.
#   advat crossplay configs/crossplay_scripted.yaml --jobs 2 --out runs/crossplay_scripted
#   advat nash runs/crossplay_scripted/payoff.csv --where scenario=Block \
#       --bootstrap 200 --episodes-csv runs/crossplay_scripted/crossplay.csv --out runs/nash_scripted
description: scripted trackers x scripted targets
episodes: 50
seed: 1
scenarios:
  - {label: Block, scenario: ../scenarios/grid_block_nav.yaml}
  - {label: Maze, scenario: ../scenarios/grid_maze_nav.yaml}
trackers:
  - {label: Oracle, policy: oracle}
  - {label: Ram, policy: rambler}
  - {label: Random, policy: random}
targets:
  - {label: Ram, policy: rambler}
  - {label: Nav, policy: navigator}
  - {label: Random, policy: random}
