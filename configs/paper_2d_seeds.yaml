# Table 1 of the paper (2D) with three seeds per tracker, for intervals over training runs
# (until experiments have a `seeds:` key). The AD-VAT target of the AD-VAT rows is seed 1's.
#   paper profile:  advat experiment configs/paper_2d_seeds.yaml --workers 16 --out runs/t1_paper
#   code profile:   advat experiment configs/paper_2d_seeds.yaml profile=code --workers 16 --out runs/t1_code
description: Table 1, 2D, three seeds per tracker
runs:
  Ram-1: {config: ram_2d.yaml, overrides: [learner.seed=1]}
  Ram-2: {config: ram_2d.yaml, overrides: [learner.seed=2]}
  Ram-3: {config: ram_2d.yaml, overrides: [learner.seed=3]}
  Nav-1: {config: nav_2d.yaml, overrides: [learner.seed=1]}
  Nav-2: {config: nav_2d.yaml, overrides: [learner.seed=2]}
  Nav-3: {config: nav_2d.yaml, overrides: [learner.seed=3]}
  AD-VAT-1: {config: advat_2d.yaml, overrides: [learner.seed=1]}
  AD-VAT-2: {config: advat_2d.yaml, overrides: [learner.seed=2]}
  AD-VAT-3: {config: advat_2d.yaml, overrides: [learner.seed=3]}
evaluate:
  episodes: 100
  settings:
    - {map: Maze, target: Ram, scenario: ../scenarios/grid_maze_ram.yaml}
    - {map: Maze, target: Nav, scenario: ../scenarios/grid_maze_nav.yaml}
    - {map: Maze, target: AD-VAT, scenario: ../scenarios/grid_maze_nav.yaml, target_from: AD-VAT-1}
    - {map: Block, target: Ram, scenario: ../scenarios/grid_block_ram.yaml}
    - {map: Block, target: Nav, scenario: ../scenarios/grid_block_nav.yaml}
    - {map: Block, target: AD-VAT, scenario: ../scenarios/grid_block_nav.yaml, target_from: AD-VAT-1}
