# Fully resolved scenario (from Maze_AD-VAT_Nav/seed3); every parameter, defaults included.
profile: code
world:
  name: gridworld
  map: maze
  size: 80
  block_ratio_max: 0.15
  maze_ratio_max: 0.03
  fixed_ratio: -1
  start: code
  view: 13
  encoding: raw
  shared_cell: own
  noop: false
reward:
  name: pzr
  A: 1
  zeta: 2
  xi: 0
  rho_star: 0
  rho_max: 6
  theta_star: 0
  theta_max: 360
  mu: 1
  nu: 0
  target_penalty: paper
tracker:
  policy: a3c
  checkpoint: /work/runs/t1/code/Nav/seed3/best.ckpt
  network: ""
  tracker_aware: false
  trp: false
  trp_weight: 1
  lr: 0.001
  entropy: 0.01
  greedy: true
  label: Nav
target:
  policy: a3c
  checkpoint: /work/runs/t1/code/AD-VAT/seed3/best.ckpt
  network: ""
  tracker_aware: true
  trp: true
  trp_weight: 1
  lr: 0.001
  entropy: 0.2
  greedy: true
  label: AD-VAT
episode:
  max_steps: 500
  lost_steps: 11
  lost_rule: distance
  lost_distance: 6
  lost_reward: -0.99
plugins: []
