# PSRO on the 2D grid (docs/game_theory.md#psro-advat-psro): start from a scratch tracker
# (uniformly random actions: the least informed strategy, so every gain is the best
# responses') against the two scripted targets of the paper, then add per iteration a
# tracker trained against the targets' meta-Nash mixture and a target trained against the
# trackers'. Paths are relative to this file.
#   advat psro configs/psro_2d.yaml --jobs 2 --workers 1 --out runs/psro_2d
#   advat psro configs/psro_2d.yaml --iterations 2 --budget 200 --out runs/psro_tiny   # smoke
description: PSRO from a scratch tracker and the scripted targets, 2D block maps
iterations: 5
meta_solver: nash      # the certified zero-sum solution (uniform, prd, last: see the docs)
# The paper's evaluation size: 100 episodes per cell, on the block maps it validates on.
episodes: 100
seed: 1
scenarios:
  - {label: Block, scenario: ../scenarios/grid_block_nav.yaml}
trackers:
  - {label: Scratch, policy: random}
targets:
  - {label: Ram, policy: rambler}
  - {label: Nav, policy: navigator}
best_response:
  # The paper's trainings with the opponent replaced by the meta-mixture: the tracker of the
  # Nav baseline (a3c, 16 workers, 150000 updates: the paper budget; --budget shortens it),
  # and the AD-VAT target (tracker-aware, TRP, PZR reward) against a frozen tracker mixture.
  tracker: nav_2d.yaml
  target: advat_2d.yaml
  # Each best response from scratch: what it finds is then owed to the mixture alone.
  warm_start: scratch
  # For both roles' trainings (key=value); PSRO drops their test phase itself, since
  # cross-play evaluates every best response.
  overrides: []
statistics: {bootstrap: 1000, seed: 1, level: 0.95}
