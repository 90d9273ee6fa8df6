# A tiny sweep for the tests: two arms x 2 seeds of a short AD-VAT training, a 5-episode
# validation every 50 updates; run it with --budget 100 --workers 1.
description: tiny sweep (tests)
seeds: 2
runs:
  zero_sum:
    config: ../../configs/quick_2d.yaml
    overrides: [reward.name=zero_sum, validation.episodes=5, validation.every=50]
  PZR: {config: ../../configs/quick_2d.yaml, overrides: [validation.episodes=5, validation.every=50]}
evaluate:
  episodes: 5
  settings:
    - {map: Block, target: Nav, scenario: ../scenarios/grid_block_nav.yaml}
    - {map: Block, target: PZR, scenario: ../scenarios/grid_block_nav.yaml, target_from: PZR}
statistics: {bootstrap: 1000, seed: 7}
