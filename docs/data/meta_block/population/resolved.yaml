episodes: 50
seed: 1
cells:
  - tracker: u0000015000
    target: u0000015000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000015000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000015000.ckpt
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
  - tracker: u0000015000
    target: u0000030000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000015000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000030000.ckpt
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
  - tracker: u0000015000
    target: u0000045000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000015000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000045000.ckpt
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
  - tracker: u0000015000
    target: u0000060000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000015000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000060000.ckpt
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
  - tracker: u0000015000
    target: u0000075000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000015000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000075000.ckpt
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
  - tracker: u0000015000
    target: u0000090000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000015000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000090000.ckpt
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
  - tracker: u0000015000
    target: u0000105000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000015000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000105000.ckpt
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
  - tracker: u0000015000
    target: u0000120000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000015000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000120000.ckpt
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
  - tracker: u0000015000
    target: u0000135000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000015000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000135000.ckpt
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
  - tracker: u0000015000
    target: u0000150000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000015000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000150000.ckpt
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
  - tracker: u0000030000
    target: u0000015000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000030000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000015000.ckpt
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
  - tracker: u0000030000
    target: u0000030000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000030000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000030000.ckpt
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
  - tracker: u0000030000
    target: u0000045000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000030000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000045000.ckpt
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
  - tracker: u0000030000
    target: u0000060000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000030000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000060000.ckpt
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
  - tracker: u0000030000
    target: u0000075000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000030000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000075000.ckpt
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
  - tracker: u0000030000
    target: u0000090000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000030000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000090000.ckpt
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
  - tracker: u0000030000
    target: u0000105000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000030000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000105000.ckpt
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
  - tracker: u0000030000
    target: u0000120000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000030000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000120000.ckpt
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
  - tracker: u0000030000
    target: u0000135000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000030000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000135000.ckpt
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
  - tracker: u0000030000
    target: u0000150000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000030000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000150000.ckpt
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
  - tracker: u0000045000
    target: u0000015000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000045000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000015000.ckpt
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
  - tracker: u0000045000
    target: u0000030000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000045000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000030000.ckpt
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
  - tracker: u0000045000
    target: u0000045000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000045000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000045000.ckpt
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
  - tracker: u0000045000
    target: u0000060000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000045000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000060000.ckpt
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
  - tracker: u0000045000
    target: u0000075000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000045000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000075000.ckpt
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
  - tracker: u0000045000
    target: u0000090000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000045000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000090000.ckpt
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
  - tracker: u0000045000
    target: u0000105000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000045000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000105000.ckpt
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
  - tracker: u0000045000
    target: u0000120000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000045000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000120000.ckpt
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
  - tracker: u0000045000
    target: u0000135000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000045000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000135000.ckpt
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
  - tracker: u0000045000
    target: u0000150000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000045000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000150000.ckpt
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
  - tracker: u0000060000
    target: u0000015000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000060000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000015000.ckpt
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
  - tracker: u0000060000
    target: u0000030000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000060000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000030000.ckpt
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
  - tracker: u0000060000
    target: u0000045000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000060000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000045000.ckpt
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
  - tracker: u0000060000
    target: u0000060000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000060000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000060000.ckpt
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
  - tracker: u0000060000
    target: u0000075000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000060000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000075000.ckpt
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
  - tracker: u0000060000
    target: u0000090000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000060000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000090000.ckpt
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
  - tracker: u0000060000
    target: u0000105000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000060000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000105000.ckpt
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
  - tracker: u0000060000
    target: u0000120000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000060000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000120000.ckpt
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
  - tracker: u0000060000
    target: u0000135000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000060000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000135000.ckpt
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
  - tracker: u0000060000
    target: u0000150000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000060000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000150000.ckpt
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
  - tracker: u0000075000
    target: u0000015000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000075000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000015000.ckpt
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
  - tracker: u0000075000
    target: u0000030000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000075000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000030000.ckpt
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
  - tracker: u0000075000
    target: u0000045000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000075000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000045000.ckpt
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
  - tracker: u0000075000
    target: u0000060000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000075000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000060000.ckpt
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
  - tracker: u0000075000
    target: u0000075000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000075000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000075000.ckpt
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
  - tracker: u0000075000
    target: u0000090000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000075000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000090000.ckpt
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
  - tracker: u0000075000
    target: u0000105000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000075000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000105000.ckpt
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
  - tracker: u0000075000
    target: u0000120000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000075000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000120000.ckpt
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
  - tracker: u0000075000
    target: u0000135000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000075000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000135000.ckpt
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
  - tracker: u0000075000
    target: u0000150000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000075000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000150000.ckpt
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
  - tracker: u0000090000
    target: u0000015000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000090000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000015000.ckpt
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
  - tracker: u0000090000
    target: u0000030000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000090000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000030000.ckpt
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
  - tracker: u0000090000
    target: u0000045000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000090000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000045000.ckpt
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
  - tracker: u0000090000
    target: u0000060000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000090000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000060000.ckpt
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
  - tracker: u0000090000
    target: u0000075000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000090000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000075000.ckpt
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
  - tracker: u0000090000
    target: u0000090000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000090000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000090000.ckpt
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
  - tracker: u0000090000
    target: u0000105000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000090000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000105000.ckpt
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
  - tracker: u0000090000
    target: u0000120000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000090000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000120000.ckpt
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
  - tracker: u0000090000
    target: u0000135000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000090000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000135000.ckpt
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
  - tracker: u0000090000
    target: u0000150000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000090000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000150000.ckpt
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
  - tracker: u0000105000
    target: u0000015000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000105000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000015000.ckpt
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
  - tracker: u0000105000
    target: u0000030000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000105000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000030000.ckpt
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
  - tracker: u0000105000
    target: u0000045000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000105000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000045000.ckpt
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
  - tracker: u0000105000
    target: u0000060000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000105000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000060000.ckpt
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
  - tracker: u0000105000
    target: u0000075000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000105000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000075000.ckpt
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
  - tracker: u0000105000
    target: u0000090000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000105000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000090000.ckpt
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
  - tracker: u0000105000
    target: u0000105000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000105000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000105000.ckpt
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
  - tracker: u0000105000
    target: u0000120000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000105000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000120000.ckpt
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
  - tracker: u0000105000
    target: u0000135000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000105000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000135000.ckpt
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
  - tracker: u0000105000
    target: u0000150000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000105000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000150000.ckpt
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
  - tracker: u0000120000
    target: u0000015000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000120000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000015000.ckpt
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
  - tracker: u0000120000
    target: u0000030000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000120000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000030000.ckpt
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
  - tracker: u0000120000
    target: u0000045000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000120000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000045000.ckpt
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
  - tracker: u0000120000
    target: u0000060000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000120000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000060000.ckpt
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
  - tracker: u0000120000
    target: u0000075000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000120000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000075000.ckpt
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
  - tracker: u0000120000
    target: u0000090000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000120000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000090000.ckpt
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
  - tracker: u0000120000
    target: u0000105000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000120000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000105000.ckpt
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
  - tracker: u0000120000
    target: u0000120000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000120000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000120000.ckpt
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
  - tracker: u0000120000
    target: u0000135000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000120000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000135000.ckpt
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
  - tracker: u0000120000
    target: u0000150000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000120000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000150000.ckpt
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
  - tracker: u0000135000
    target: u0000015000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000135000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000015000.ckpt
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
  - tracker: u0000135000
    target: u0000030000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000135000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000030000.ckpt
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
  - tracker: u0000135000
    target: u0000045000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000135000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000045000.ckpt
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
  - tracker: u0000135000
    target: u0000060000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000135000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000060000.ckpt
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
  - tracker: u0000135000
    target: u0000075000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000135000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000075000.ckpt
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
  - tracker: u0000135000
    target: u0000090000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000135000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000090000.ckpt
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
  - tracker: u0000135000
    target: u0000105000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000135000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000105000.ckpt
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
  - tracker: u0000135000
    target: u0000120000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000135000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000120000.ckpt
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
  - tracker: u0000135000
    target: u0000135000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000135000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000135000.ckpt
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
  - tracker: u0000135000
    target: u0000150000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000135000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000150000.ckpt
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
  - tracker: u0000150000
    target: u0000015000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000150000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000015000.ckpt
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
  - tracker: u0000150000
    target: u0000030000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000150000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000030000.ckpt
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
  - tracker: u0000150000
    target: u0000045000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000150000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000045000.ckpt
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
  - tracker: u0000150000
    target: u0000060000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000150000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000060000.ckpt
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
  - tracker: u0000150000
    target: u0000075000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000150000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000075000.ckpt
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
  - tracker: u0000150000
    target: u0000090000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000150000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000090000.ckpt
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
  - tracker: u0000150000
    target: u0000105000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000150000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000105000.ckpt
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
  - tracker: u0000150000
    target: u0000120000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000150000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000120000.ckpt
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
  - tracker: u0000150000
    target: u0000135000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000150000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000135000.ckpt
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
  - tracker: u0000150000
    target: u0000150000
    scenario: train
    resolved:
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000150000.ckpt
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
        checkpoint: /work/runs/advat_s1/snapshots/u0000150000.ckpt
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
