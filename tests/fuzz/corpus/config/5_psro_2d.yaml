description: PSRO from a scratch tracker and the scripted targets, 2D block maps
iterations: 5
meta_solver: nash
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
  tracker: nav_2d.yaml
  target: advat_2d.yaml
  warm_start: scratch
  overrides: [learner.global_updates=150000]
statistics: {bootstrap: 1000, seed: 1, level: 0.95}
