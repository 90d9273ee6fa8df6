# A grid sweep: the partial zero-sum reward's penalty mu (paper eq. 6) at three values, with
# 3 seeds each (9 trials, arms "AD-VAT@reward.mu=0.5" ...). Several grid axes multiply.
#   advat experiment configs/pzr_mu_grid_2d.yaml --budget 20000 --jobs 2 --workers 1 --out runs/mu_grid
description: AD-VAT in 2D, PZR penalty mu swept
seeds: 3
grid:
  reward.mu: [0.5, 1, 2]
runs:
  AD-VAT: advat_2d.yaml
evaluate:
  episodes: 100
  settings:
    - {map: Block, target: Nav, scenario: ../scenarios/grid_block_nav.yaml}
    - {map: Maze, target: Nav, scenario: ../scenarios/grid_maze_nav.yaml}
statistics:
  bootstrap: 10000     # resamples B of every interval
  seed: 1              # seed of the resampling
  level: 0.95
  thresholds: [250, 300]  # validation AR levels of steps_to_<t> / seconds_to_<t>
