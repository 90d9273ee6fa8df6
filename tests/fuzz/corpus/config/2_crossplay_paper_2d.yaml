# Cross-play of the trackers of configs/paper_2d.yaml (train them first with
# `advat experiment configs/paper_2d.yaml --out runs/paper_2d`) against the scripted targets
# and the AD-VAT run's learned target: Table 1 as a meta-game.
#   advat crossplay configs/crossplay_paper_2d.yaml --jobs 2 --out runs/crossplay_2d
#   advat nash runs/crossplay_2d/payoff.csv --where scenario=Block --out runs/nash_2d
description: paper_2d trackers x targets
episodes: 100
seed: 1
scenarios:
  - {label: Maze, scenario: ../scenarios/grid_maze_nav.yaml}
  - {label: Block, scenario: ../scenarios/grid_block_nav.yaml}
trackers:
  - {label: Ram, checkpoint: ../runs/paper_2d/Ram/best.ckpt}
  - {label: Nav, checkpoint: ../runs/paper_2d/Nav/best.ckpt}
  - {label: AD-VAT, checkpoint: ../runs/paper_2d/AD-VAT/best.ckpt}
targets:
  - {label: Ram, policy: rambler}
  - {label: Nav, policy: navigator}
  - {label: AD-VAT, checkpoint: ../runs/paper_2d/AD-VAT/best.ckpt}
