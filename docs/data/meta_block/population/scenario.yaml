# The training scenario of /work/runs/advat_s1
profile: paper
world:
  name: gridworld
  map: block
  size: 80
  block_ratio_max: 0.15
  maze_ratio_max: 0.03
  fixed_ratio: -1
  start: paper
  view: 13
  encoding: raw
  shared_cell: sum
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
  checkpoint: ""
  network: tracker_2d
  tracker_aware: false
  trp: false
  trp_weight: 1
  lr: 0.001
  entropy: 0.01
  greedy: true
  label: ""
target:
  policy: a3c
  checkpoint: ""
  network: target_2d
  tracker_aware: true
  trp: true
  trp_weight: 1
  lr: 0.001
  entropy: 0.2
  greedy: true
  label: ""
episode:
  max_steps: 500
  lost_steps: 10
  lost_rule: distance
  lost_distance: 6
  lost_reward: -0.99
plugins: []
