# Fully resolved scenario (from Snow_Ram_Nav); every parameter, defaults included.
profile: paper
world:
  name: odeworld
  scene: snow_village
  randomize: false
  layout: fixed
  layout_seed: 1
  size_x: 0
  size_y: 0
  wall_height: 0
  obstacles: 0
  bumps: -1
  puddles: -1
  snow: -1
  agent_radius: 0.25
  agent_height: 1.7
  eye_height: 1.5
  fov_deg: 90
  view_distance: 10
  step_seconds: 0.1
  substeps: 4
  reset_distance: 2.5
  cell_size: 0.25
  obs_size: 80
  color: false
  render: direct
reward:
  name: pzr
  A: 1
  zeta: 2
  xi: 2
  rho_star: 2.5
  rho_max: 5
  theta_star: 0
  theta_max: 90
  mu: 2
  nu: 2
  target_penalty: paper
tracker:
  policy: a3c
  checkpoint: /work/runs/fig4_50k_scripted/Nav/best.ckpt
  network: ""
  tracker_aware: false
  trp: false
  trp_weight: 1
  lr: 0.0001
  entropy: 0.01
  greedy: true
  label: Nav
target:
  policy: rambler
  hold_min: 1
  hold_max: 20
  sequence_prob: 0
  hold_overlap: false
  first_sequence: false
episode:
  max_steps: 500
  lost_steps: 20
  lost_rule: reward
  lost_distance: 5
  lost_reward: -0.99
plugins: []
