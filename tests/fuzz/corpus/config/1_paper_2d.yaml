# Table 1 of the paper (2D): trackers trained against Ram, against Nav, and with AD-VAT,
# each tested against the Ram, Nav and AD-VAT targets on maze and block maps.
# Three seeds per tracker: Table 1 is printed as mean [95% bootstrap interval over seeds].
#   full (paper budget):  advat experiment configs/paper_2d.yaml --jobs 2 --workers 1 --out runs/paper_2d
#   short version:        advat experiment configs/paper_2d.yaml --budget 20000 --jobs 2 --workers 1
description: Table 1, 2D
seeds: 3
runs:
  Ram: ram_2d.yaml
  Nav: nav_2d.yaml
  AD-VAT: advat_2d.yaml
evaluate:
  episodes: 100
  settings:
    - {map: Maze, target: Ram, scenario: ../scenarios/grid_maze_ram.yaml}
    - {map: Maze, target: Nav, scenario: ../scenarios/grid_maze_nav.yaml}
    - {map: Maze, target: AD-VAT, scenario: ../scenarios/grid_maze_nav.yaml, target_from: AD-VAT}
    - {map: Block, target: Ram, scenario: ../scenarios/grid_block_ram.yaml}
    - {map: Block, target: Nav, scenario: ../scenarios/grid_block_nav.yaml}
    - {map: Block, target: AD-VAT, scenario: ../scenarios/grid_block_nav.yaml, target_from: AD-VAT}
