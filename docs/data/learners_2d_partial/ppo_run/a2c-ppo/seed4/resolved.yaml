scenario:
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
scenario_source: /work/runs/src5/scenarios/grid_block_advat.yaml
learner:
  name: a2c
  adam_beta1: 0.9
  adam_beta2: 0.999
  adam_eps: 0.001
  algorithm: ppo
  amsgrad: true
  gamma: 0.9
  global_updates: 1172
  grad_clip: 0
  num_envs: 128
  ppo_clip: 0.2
  ppo_epochs: 4
  ppo_minibatches: 16
  progress_seconds: 2
  rollout_steps: 20
  seed: 4
  snapshot_every: 0
  tau: 1
  value_weight: 0.5
  warm_start: ""
  workers: 2
validation:
  scenario:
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
      policy: oracle
      standoff: 0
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
  scenario_source: /work/runs/src5/scenarios/grid_block_nav.yaml
  episodes: 100
  every: 16
  opponent: scenario
test:
  scenarios:
    - /work/runs/src5/scenarios/grid_block_nav.yaml
    - /work/runs/src5/scenarios/grid_maze_nav.yaml
    - /work/runs/src5/scenarios/grid_block_ram.yaml
    - /work/runs/src5/scenarios/grid_maze_ram.yaml
  episodes: 100
build:
  version: 0.1.0
  commit: fea401d7caea
  isa: x86-64-v4
