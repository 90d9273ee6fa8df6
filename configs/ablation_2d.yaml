# The paper's 2D ablation (fig. 3 right): partial zero-sum reward (PZR) on/off x
# tracker-aware target (TAM) on/off; every learning target keeps its TRP head, as the
# paper's "naive" method (own observation + TRP, zero-sum). Compare the runs' learning
# curves (<run>/metrics.csv: val_ar_mean vs env_steps) and the final table.
#   advat experiment configs/ablation_2d.yaml --budget 20000 --workers 2 --out runs/ablation
description: PZR x TAM ablation, 2D
runs:
  naive: {config: advat_2d.yaml, overrides: [reward.name=zero_sum, target.tracker_aware=false]}
  TAM: {config: advat_2d.yaml, overrides: [reward.name=zero_sum]}
  PZR: {config: advat_2d.yaml, overrides: [target.tracker_aware=false]}
  PZR+TAM: advat_2d.yaml
evaluate:
  episodes: 100
  settings:
    - {map: Block, target: Nav, scenario: ../scenarios/grid_block_nav.yaml}
    - {map: Block, target: Ram, scenario: ../scenarios/grid_block_ram.yaml}
    - {map: Maze, target: Nav, scenario: ../scenarios/grid_maze_nav.yaml}
