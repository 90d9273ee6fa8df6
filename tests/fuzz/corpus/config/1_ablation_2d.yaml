# The paper's 2D ablation (fig. 3 right): partial zero-sum reward (PZR) on/off x
# tracker-aware target (TAM) on/off; every learning target keeps its TRP head, as the
# paper's "naive" method (own observation + TRP, zero-sum). Every arm is trained with 5
# seeds; the summary gives each arm's mean with a bootstrap interval over seeds, the paired
# differences between arms (resolved or not), learning_curves.png (one band per arm) and
# trials.csv / arms.csv / paired.csv (docs/csv.md).
#   paper budget, 2 cores: advat experiment configs/ablation_2d.yaml --jobs 2 --workers 1 --out runs/ablation
#   short version:         add --budget 20000; a cluster: docs/cluster.md
description: PZR x TAM ablation, 2D
seeds: 5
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
