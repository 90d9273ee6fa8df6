# Fully resolved scenario (from Block_Nav_B128-ppo4-M4/seed3); every parameter, defaults included.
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
  checkpoint: /work/runs/a2c_minibatch/B128-ppo4-M4/seed3/best.ckpt
  network: ""
  tracker_aware: false
  trp: false
  trp_weight: 1
  lr: 0.001
  entropy: 0.01
  greedy: true
  label: B128-ppo4-M4
target:
  policy: navigator
  goal_radius: 0.5
  stuck_steps: 10
  goal_draws: 5
  heuristic: manhattan
episode:
  max_steps: 500
  lost_steps: 10
  lost_rule: distance
  lost_distance: 6
  lost_reward: -0.99
plugins: []
