scenario:
  profile: paper
  world:
    name: odeworld
    scene: dr_room
    randomize: true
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
    checkpoint: ""
    network: tracker_3d
    tracker_aware: false
    trp: false
    trp_weight: 1
    lr: 0.0001
    entropy: 0.01
    greedy: true
    label: ""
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
scenario_source: /work/runs/src/scenarios/ode_dr_room_train_ram.yaml
learner:
  name: a3c
  adam_beta1: 0.9
  adam_beta2: 0.999
  adam_eps: 0.001
  amsgrad: true
  gamma: 0.9
  global_updates: 50000
  grad_clip: 0
  progress_seconds: 2
  rollout_steps: 20
  seed: 1
  snapshot_every: 0
  tau: 1
  value_weight: 0.5
  warm_start: ""
  workers: 2
validation:
  scenario:
    profile: paper
    world:
      name: odeworld
      scene: dr_room
      randomize: true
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
      policy: oracle
      standoff: 2.5
    target:
      policy: navigator
      goal_radius: 0.5
      stuck_steps: 20
      goal_draws: 5
      heuristic: manhattan
    episode:
      max_steps: 500
      lost_steps: 20
      lost_rule: reward
      lost_distance: 5
      lost_reward: -0.99
    plugins: []
  scenario_source: /work/runs/src/scenarios/ode_dr_room.yaml
  episodes: 20
  every: 1000
  opponent: scenario
test:
  episodes: 100
build:
  version: 0.1.0
  commit: 08bf1abd4907
  isa: x86-64-v4
