episodes: 30
seed: 1
cells:
  - tracker: Ram
    target: Ram
    scenario: Block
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
        checkpoint: runs/paper_2d/Ram/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: rambler
        hold_min: 1
        hold_max: 9
        sequence_prob: 0
        hold_overlap: false
        first_sequence: false
      episode:
        max_steps: 500
        lost_steps: 10
        lost_rule: distance
        lost_distance: 6
        lost_reward: -0.99
      plugins: []
  - tracker: Ram
    target: Nav
    scenario: Block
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
        checkpoint: runs/paper_2d/Ram/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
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
  - tracker: Ram
    target: AD-VAT
    scenario: Block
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
        checkpoint: runs/paper_2d/Ram/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/paper_2d/AD-VAT/seed1/best.ckpt
        network: ""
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
  - tracker: Ram
    target: AD-VAT@u0000015000
    scenario: Block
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
        checkpoint: runs/paper_2d/Ram/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000015000.ckpt
        network: ""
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
  - tracker: Ram
    target: AD-VAT@u0000030000
    scenario: Block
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
        checkpoint: runs/paper_2d/Ram/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000030000.ckpt
        network: ""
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
  - tracker: Ram
    target: AD-VAT@u0000045000
    scenario: Block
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
        checkpoint: runs/paper_2d/Ram/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000045000.ckpt
        network: ""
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
  - tracker: Ram
    target: AD-VAT@u0000060000
    scenario: Block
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
        checkpoint: runs/paper_2d/Ram/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000060000.ckpt
        network: ""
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
  - tracker: Ram
    target: AD-VAT@u0000075000
    scenario: Block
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
        checkpoint: runs/paper_2d/Ram/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000075000.ckpt
        network: ""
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
  - tracker: Ram
    target: AD-VAT@u0000090000
    scenario: Block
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
        checkpoint: runs/paper_2d/Ram/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000090000.ckpt
        network: ""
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
  - tracker: Ram
    target: AD-VAT@u0000105000
    scenario: Block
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
        checkpoint: runs/paper_2d/Ram/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000105000.ckpt
        network: ""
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
  - tracker: Ram
    target: AD-VAT@u0000120000
    scenario: Block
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
        checkpoint: runs/paper_2d/Ram/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000120000.ckpt
        network: ""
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
  - tracker: Ram
    target: AD-VAT@u0000135000
    scenario: Block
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
        checkpoint: runs/paper_2d/Ram/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000135000.ckpt
        network: ""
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
  - tracker: Ram
    target: AD-VAT@u0000150000
    scenario: Block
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
        checkpoint: runs/paper_2d/Ram/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000150000.ckpt
        network: ""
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
  - tracker: Ram
    target: BR-Ram@seed1
    scenario: Block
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
        checkpoint: runs/paper_2d/Ram/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed1/best.ckpt
        network: ""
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
  - tracker: Ram
    target: BR-Ram@seed2
    scenario: Block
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
        checkpoint: runs/paper_2d/Ram/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed2/best.ckpt
        network: ""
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
  - tracker: Ram
    target: BR-Ram@seed3
    scenario: Block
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
        checkpoint: runs/paper_2d/Ram/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed3/best.ckpt
        network: ""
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
  - tracker: Ram
    target: BR-Nav@seed1
    scenario: Block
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
        checkpoint: runs/paper_2d/Ram/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed1/best.ckpt
        network: ""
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
  - tracker: Ram
    target: BR-Nav@seed2
    scenario: Block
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
        checkpoint: runs/paper_2d/Ram/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed2/best.ckpt
        network: ""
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
  - tracker: Ram
    target: BR-Nav@seed3
    scenario: Block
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
        checkpoint: runs/paper_2d/Ram/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed3/best.ckpt
        network: ""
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
  - tracker: Ram
    target: BR-AD-VAT@seed1
    scenario: Block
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
        checkpoint: runs/paper_2d/Ram/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed1/best.ckpt
        network: ""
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
  - tracker: Ram
    target: BR-AD-VAT@seed2
    scenario: Block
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
        checkpoint: runs/paper_2d/Ram/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed2/best.ckpt
        network: ""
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
  - tracker: Ram
    target: BR-AD-VAT@seed3
    scenario: Block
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
        checkpoint: runs/paper_2d/Ram/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed3/best.ckpt
        network: ""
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
  - tracker: Nav
    target: Ram
    scenario: Block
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
        checkpoint: runs/paper_2d/Nav/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: rambler
        hold_min: 1
        hold_max: 9
        sequence_prob: 0
        hold_overlap: false
        first_sequence: false
      episode:
        max_steps: 500
        lost_steps: 10
        lost_rule: distance
        lost_distance: 6
        lost_reward: -0.99
      plugins: []
  - tracker: Nav
    target: Nav
    scenario: Block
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
        checkpoint: runs/paper_2d/Nav/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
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
  - tracker: Nav
    target: AD-VAT
    scenario: Block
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
        checkpoint: runs/paper_2d/Nav/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/paper_2d/AD-VAT/seed1/best.ckpt
        network: ""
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
  - tracker: Nav
    target: AD-VAT@u0000015000
    scenario: Block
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
        checkpoint: runs/paper_2d/Nav/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000015000.ckpt
        network: ""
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
  - tracker: Nav
    target: AD-VAT@u0000030000
    scenario: Block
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
        checkpoint: runs/paper_2d/Nav/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000030000.ckpt
        network: ""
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
  - tracker: Nav
    target: AD-VAT@u0000045000
    scenario: Block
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
        checkpoint: runs/paper_2d/Nav/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000045000.ckpt
        network: ""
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
  - tracker: Nav
    target: AD-VAT@u0000060000
    scenario: Block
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
        checkpoint: runs/paper_2d/Nav/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000060000.ckpt
        network: ""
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
  - tracker: Nav
    target: AD-VAT@u0000075000
    scenario: Block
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
        checkpoint: runs/paper_2d/Nav/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000075000.ckpt
        network: ""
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
  - tracker: Nav
    target: AD-VAT@u0000090000
    scenario: Block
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
        checkpoint: runs/paper_2d/Nav/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000090000.ckpt
        network: ""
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
  - tracker: Nav
    target: AD-VAT@u0000105000
    scenario: Block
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
        checkpoint: runs/paper_2d/Nav/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000105000.ckpt
        network: ""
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
  - tracker: Nav
    target: AD-VAT@u0000120000
    scenario: Block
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
        checkpoint: runs/paper_2d/Nav/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000120000.ckpt
        network: ""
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
  - tracker: Nav
    target: AD-VAT@u0000135000
    scenario: Block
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
        checkpoint: runs/paper_2d/Nav/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000135000.ckpt
        network: ""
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
  - tracker: Nav
    target: AD-VAT@u0000150000
    scenario: Block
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
        checkpoint: runs/paper_2d/Nav/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000150000.ckpt
        network: ""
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
  - tracker: Nav
    target: BR-Ram@seed1
    scenario: Block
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
        checkpoint: runs/paper_2d/Nav/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed1/best.ckpt
        network: ""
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
  - tracker: Nav
    target: BR-Ram@seed2
    scenario: Block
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
        checkpoint: runs/paper_2d/Nav/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed2/best.ckpt
        network: ""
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
  - tracker: Nav
    target: BR-Ram@seed3
    scenario: Block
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
        checkpoint: runs/paper_2d/Nav/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed3/best.ckpt
        network: ""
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
  - tracker: Nav
    target: BR-Nav@seed1
    scenario: Block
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
        checkpoint: runs/paper_2d/Nav/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed1/best.ckpt
        network: ""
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
  - tracker: Nav
    target: BR-Nav@seed2
    scenario: Block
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
        checkpoint: runs/paper_2d/Nav/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed2/best.ckpt
        network: ""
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
  - tracker: Nav
    target: BR-Nav@seed3
    scenario: Block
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
        checkpoint: runs/paper_2d/Nav/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed3/best.ckpt
        network: ""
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
  - tracker: Nav
    target: BR-AD-VAT@seed1
    scenario: Block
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
        checkpoint: runs/paper_2d/Nav/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed1/best.ckpt
        network: ""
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
  - tracker: Nav
    target: BR-AD-VAT@seed2
    scenario: Block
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
        checkpoint: runs/paper_2d/Nav/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed2/best.ckpt
        network: ""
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
  - tracker: Nav
    target: BR-AD-VAT@seed3
    scenario: Block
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
        checkpoint: runs/paper_2d/Nav/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed3/best.ckpt
        network: ""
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
  - tracker: AD-VAT
    target: Ram
    scenario: Block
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
        checkpoint: runs/paper_2d/AD-VAT/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: rambler
        hold_min: 1
        hold_max: 9
        sequence_prob: 0
        hold_overlap: false
        first_sequence: false
      episode:
        max_steps: 500
        lost_steps: 10
        lost_rule: distance
        lost_distance: 6
        lost_reward: -0.99
      plugins: []
  - tracker: AD-VAT
    target: Nav
    scenario: Block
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
        checkpoint: runs/paper_2d/AD-VAT/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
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
  - tracker: AD-VAT
    target: AD-VAT
    scenario: Block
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
        checkpoint: runs/paper_2d/AD-VAT/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/paper_2d/AD-VAT/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT
    target: AD-VAT@u0000015000
    scenario: Block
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
        checkpoint: runs/paper_2d/AD-VAT/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000015000.ckpt
        network: ""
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
  - tracker: AD-VAT
    target: AD-VAT@u0000030000
    scenario: Block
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
        checkpoint: runs/paper_2d/AD-VAT/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000030000.ckpt
        network: ""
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
  - tracker: AD-VAT
    target: AD-VAT@u0000045000
    scenario: Block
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
        checkpoint: runs/paper_2d/AD-VAT/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000045000.ckpt
        network: ""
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
  - tracker: AD-VAT
    target: AD-VAT@u0000060000
    scenario: Block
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
        checkpoint: runs/paper_2d/AD-VAT/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000060000.ckpt
        network: ""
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
  - tracker: AD-VAT
    target: AD-VAT@u0000075000
    scenario: Block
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
        checkpoint: runs/paper_2d/AD-VAT/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000075000.ckpt
        network: ""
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
  - tracker: AD-VAT
    target: AD-VAT@u0000090000
    scenario: Block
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
        checkpoint: runs/paper_2d/AD-VAT/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000090000.ckpt
        network: ""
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
  - tracker: AD-VAT
    target: AD-VAT@u0000105000
    scenario: Block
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
        checkpoint: runs/paper_2d/AD-VAT/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000105000.ckpt
        network: ""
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
  - tracker: AD-VAT
    target: AD-VAT@u0000120000
    scenario: Block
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
        checkpoint: runs/paper_2d/AD-VAT/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000120000.ckpt
        network: ""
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
  - tracker: AD-VAT
    target: AD-VAT@u0000135000
    scenario: Block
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
        checkpoint: runs/paper_2d/AD-VAT/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000135000.ckpt
        network: ""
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
  - tracker: AD-VAT
    target: AD-VAT@u0000150000
    scenario: Block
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
        checkpoint: runs/paper_2d/AD-VAT/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000150000.ckpt
        network: ""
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
  - tracker: AD-VAT
    target: BR-Ram@seed1
    scenario: Block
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
        checkpoint: runs/paper_2d/AD-VAT/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT
    target: BR-Ram@seed2
    scenario: Block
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
        checkpoint: runs/paper_2d/AD-VAT/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed2/best.ckpt
        network: ""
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
  - tracker: AD-VAT
    target: BR-Ram@seed3
    scenario: Block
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
        checkpoint: runs/paper_2d/AD-VAT/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed3/best.ckpt
        network: ""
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
  - tracker: AD-VAT
    target: BR-Nav@seed1
    scenario: Block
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
        checkpoint: runs/paper_2d/AD-VAT/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT
    target: BR-Nav@seed2
    scenario: Block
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
        checkpoint: runs/paper_2d/AD-VAT/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed2/best.ckpt
        network: ""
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
  - tracker: AD-VAT
    target: BR-Nav@seed3
    scenario: Block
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
        checkpoint: runs/paper_2d/AD-VAT/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed3/best.ckpt
        network: ""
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
  - tracker: AD-VAT
    target: BR-AD-VAT@seed1
    scenario: Block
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
        checkpoint: runs/paper_2d/AD-VAT/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT
    target: BR-AD-VAT@seed2
    scenario: Block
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
        checkpoint: runs/paper_2d/AD-VAT/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed2/best.ckpt
        network: ""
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
  - tracker: AD-VAT
    target: BR-AD-VAT@seed3
    scenario: Block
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
        checkpoint: runs/paper_2d/AD-VAT/seed1/best.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed3/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000015000
    target: Ram
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000015000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: rambler
        hold_min: 1
        hold_max: 9
        sequence_prob: 0
        hold_overlap: false
        first_sequence: false
      episode:
        max_steps: 500
        lost_steps: 10
        lost_rule: distance
        lost_distance: 6
        lost_reward: -0.99
      plugins: []
  - tracker: AD-VAT@u0000015000
    target: Nav
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000015000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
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
  - tracker: AD-VAT@u0000015000
    target: AD-VAT
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000015000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/paper_2d/AD-VAT/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000015000
    target: AD-VAT@u0000015000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000015000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000015000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000015000
    target: AD-VAT@u0000030000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000015000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000030000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000015000
    target: AD-VAT@u0000045000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000015000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000045000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000015000
    target: AD-VAT@u0000060000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000015000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000060000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000015000
    target: AD-VAT@u0000075000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000015000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000075000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000015000
    target: AD-VAT@u0000090000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000015000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000090000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000015000
    target: AD-VAT@u0000105000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000015000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000105000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000015000
    target: AD-VAT@u0000120000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000015000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000120000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000015000
    target: AD-VAT@u0000135000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000015000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000135000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000015000
    target: AD-VAT@u0000150000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000015000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000150000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000015000
    target: BR-Ram@seed1
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000015000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000015000
    target: BR-Ram@seed2
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000015000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed2/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000015000
    target: BR-Ram@seed3
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000015000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed3/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000015000
    target: BR-Nav@seed1
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000015000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000015000
    target: BR-Nav@seed2
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000015000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed2/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000015000
    target: BR-Nav@seed3
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000015000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed3/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000015000
    target: BR-AD-VAT@seed1
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000015000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000015000
    target: BR-AD-VAT@seed2
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000015000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed2/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000015000
    target: BR-AD-VAT@seed3
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000015000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed3/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000030000
    target: Ram
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000030000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: rambler
        hold_min: 1
        hold_max: 9
        sequence_prob: 0
        hold_overlap: false
        first_sequence: false
      episode:
        max_steps: 500
        lost_steps: 10
        lost_rule: distance
        lost_distance: 6
        lost_reward: -0.99
      plugins: []
  - tracker: AD-VAT@u0000030000
    target: Nav
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000030000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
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
  - tracker: AD-VAT@u0000030000
    target: AD-VAT
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000030000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/paper_2d/AD-VAT/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000030000
    target: AD-VAT@u0000015000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000030000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000015000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000030000
    target: AD-VAT@u0000030000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000030000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000030000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000030000
    target: AD-VAT@u0000045000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000030000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000045000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000030000
    target: AD-VAT@u0000060000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000030000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000060000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000030000
    target: AD-VAT@u0000075000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000030000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000075000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000030000
    target: AD-VAT@u0000090000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000030000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000090000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000030000
    target: AD-VAT@u0000105000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000030000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000105000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000030000
    target: AD-VAT@u0000120000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000030000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000120000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000030000
    target: AD-VAT@u0000135000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000030000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000135000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000030000
    target: AD-VAT@u0000150000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000030000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000150000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000030000
    target: BR-Ram@seed1
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000030000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000030000
    target: BR-Ram@seed2
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000030000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed2/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000030000
    target: BR-Ram@seed3
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000030000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed3/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000030000
    target: BR-Nav@seed1
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000030000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000030000
    target: BR-Nav@seed2
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000030000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed2/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000030000
    target: BR-Nav@seed3
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000030000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed3/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000030000
    target: BR-AD-VAT@seed1
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000030000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000030000
    target: BR-AD-VAT@seed2
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000030000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed2/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000030000
    target: BR-AD-VAT@seed3
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000030000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed3/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000045000
    target: Ram
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000045000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: rambler
        hold_min: 1
        hold_max: 9
        sequence_prob: 0
        hold_overlap: false
        first_sequence: false
      episode:
        max_steps: 500
        lost_steps: 10
        lost_rule: distance
        lost_distance: 6
        lost_reward: -0.99
      plugins: []
  - tracker: AD-VAT@u0000045000
    target: Nav
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000045000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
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
  - tracker: AD-VAT@u0000045000
    target: AD-VAT
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000045000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/paper_2d/AD-VAT/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000045000
    target: AD-VAT@u0000015000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000045000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000015000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000045000
    target: AD-VAT@u0000030000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000045000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000030000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000045000
    target: AD-VAT@u0000045000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000045000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000045000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000045000
    target: AD-VAT@u0000060000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000045000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000060000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000045000
    target: AD-VAT@u0000075000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000045000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000075000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000045000
    target: AD-VAT@u0000090000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000045000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000090000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000045000
    target: AD-VAT@u0000105000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000045000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000105000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000045000
    target: AD-VAT@u0000120000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000045000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000120000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000045000
    target: AD-VAT@u0000135000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000045000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000135000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000045000
    target: AD-VAT@u0000150000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000045000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000150000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000045000
    target: BR-Ram@seed1
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000045000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000045000
    target: BR-Ram@seed2
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000045000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed2/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000045000
    target: BR-Ram@seed3
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000045000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed3/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000045000
    target: BR-Nav@seed1
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000045000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000045000
    target: BR-Nav@seed2
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000045000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed2/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000045000
    target: BR-Nav@seed3
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000045000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed3/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000045000
    target: BR-AD-VAT@seed1
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000045000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000045000
    target: BR-AD-VAT@seed2
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000045000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed2/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000045000
    target: BR-AD-VAT@seed3
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000045000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed3/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000060000
    target: Ram
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000060000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: rambler
        hold_min: 1
        hold_max: 9
        sequence_prob: 0
        hold_overlap: false
        first_sequence: false
      episode:
        max_steps: 500
        lost_steps: 10
        lost_rule: distance
        lost_distance: 6
        lost_reward: -0.99
      plugins: []
  - tracker: AD-VAT@u0000060000
    target: Nav
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000060000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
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
  - tracker: AD-VAT@u0000060000
    target: AD-VAT
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000060000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/paper_2d/AD-VAT/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000060000
    target: AD-VAT@u0000015000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000060000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000015000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000060000
    target: AD-VAT@u0000030000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000060000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000030000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000060000
    target: AD-VAT@u0000045000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000060000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000045000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000060000
    target: AD-VAT@u0000060000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000060000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000060000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000060000
    target: AD-VAT@u0000075000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000060000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000075000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000060000
    target: AD-VAT@u0000090000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000060000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000090000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000060000
    target: AD-VAT@u0000105000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000060000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000105000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000060000
    target: AD-VAT@u0000120000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000060000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000120000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000060000
    target: AD-VAT@u0000135000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000060000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000135000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000060000
    target: AD-VAT@u0000150000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000060000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000150000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000060000
    target: BR-Ram@seed1
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000060000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000060000
    target: BR-Ram@seed2
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000060000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed2/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000060000
    target: BR-Ram@seed3
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000060000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed3/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000060000
    target: BR-Nav@seed1
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000060000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000060000
    target: BR-Nav@seed2
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000060000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed2/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000060000
    target: BR-Nav@seed3
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000060000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed3/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000060000
    target: BR-AD-VAT@seed1
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000060000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000060000
    target: BR-AD-VAT@seed2
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000060000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed2/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000060000
    target: BR-AD-VAT@seed3
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000060000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed3/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000075000
    target: Ram
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000075000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: rambler
        hold_min: 1
        hold_max: 9
        sequence_prob: 0
        hold_overlap: false
        first_sequence: false
      episode:
        max_steps: 500
        lost_steps: 10
        lost_rule: distance
        lost_distance: 6
        lost_reward: -0.99
      plugins: []
  - tracker: AD-VAT@u0000075000
    target: Nav
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000075000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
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
  - tracker: AD-VAT@u0000075000
    target: AD-VAT
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000075000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/paper_2d/AD-VAT/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000075000
    target: AD-VAT@u0000015000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000075000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000015000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000075000
    target: AD-VAT@u0000030000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000075000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000030000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000075000
    target: AD-VAT@u0000045000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000075000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000045000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000075000
    target: AD-VAT@u0000060000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000075000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000060000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000075000
    target: AD-VAT@u0000075000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000075000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000075000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000075000
    target: AD-VAT@u0000090000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000075000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000090000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000075000
    target: AD-VAT@u0000105000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000075000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000105000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000075000
    target: AD-VAT@u0000120000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000075000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000120000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000075000
    target: AD-VAT@u0000135000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000075000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000135000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000075000
    target: AD-VAT@u0000150000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000075000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000150000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000075000
    target: BR-Ram@seed1
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000075000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000075000
    target: BR-Ram@seed2
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000075000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed2/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000075000
    target: BR-Ram@seed3
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000075000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed3/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000075000
    target: BR-Nav@seed1
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000075000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000075000
    target: BR-Nav@seed2
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000075000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed2/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000075000
    target: BR-Nav@seed3
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000075000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed3/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000075000
    target: BR-AD-VAT@seed1
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000075000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000075000
    target: BR-AD-VAT@seed2
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000075000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed2/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000075000
    target: BR-AD-VAT@seed3
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000075000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed3/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000090000
    target: Ram
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000090000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: rambler
        hold_min: 1
        hold_max: 9
        sequence_prob: 0
        hold_overlap: false
        first_sequence: false
      episode:
        max_steps: 500
        lost_steps: 10
        lost_rule: distance
        lost_distance: 6
        lost_reward: -0.99
      plugins: []
  - tracker: AD-VAT@u0000090000
    target: Nav
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000090000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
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
  - tracker: AD-VAT@u0000090000
    target: AD-VAT
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000090000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/paper_2d/AD-VAT/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000090000
    target: AD-VAT@u0000015000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000090000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000015000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000090000
    target: AD-VAT@u0000030000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000090000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000030000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000090000
    target: AD-VAT@u0000045000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000090000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000045000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000090000
    target: AD-VAT@u0000060000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000090000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000060000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000090000
    target: AD-VAT@u0000075000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000090000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000075000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000090000
    target: AD-VAT@u0000090000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000090000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000090000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000090000
    target: AD-VAT@u0000105000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000090000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000105000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000090000
    target: AD-VAT@u0000120000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000090000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000120000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000090000
    target: AD-VAT@u0000135000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000090000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000135000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000090000
    target: AD-VAT@u0000150000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000090000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000150000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000090000
    target: BR-Ram@seed1
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000090000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000090000
    target: BR-Ram@seed2
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000090000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed2/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000090000
    target: BR-Ram@seed3
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000090000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed3/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000090000
    target: BR-Nav@seed1
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000090000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000090000
    target: BR-Nav@seed2
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000090000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed2/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000090000
    target: BR-Nav@seed3
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000090000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed3/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000090000
    target: BR-AD-VAT@seed1
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000090000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000090000
    target: BR-AD-VAT@seed2
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000090000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed2/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000090000
    target: BR-AD-VAT@seed3
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000090000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed3/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000105000
    target: Ram
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000105000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: rambler
        hold_min: 1
        hold_max: 9
        sequence_prob: 0
        hold_overlap: false
        first_sequence: false
      episode:
        max_steps: 500
        lost_steps: 10
        lost_rule: distance
        lost_distance: 6
        lost_reward: -0.99
      plugins: []
  - tracker: AD-VAT@u0000105000
    target: Nav
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000105000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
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
  - tracker: AD-VAT@u0000105000
    target: AD-VAT
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000105000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/paper_2d/AD-VAT/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000105000
    target: AD-VAT@u0000015000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000105000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000015000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000105000
    target: AD-VAT@u0000030000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000105000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000030000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000105000
    target: AD-VAT@u0000045000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000105000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000045000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000105000
    target: AD-VAT@u0000060000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000105000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000060000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000105000
    target: AD-VAT@u0000075000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000105000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000075000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000105000
    target: AD-VAT@u0000090000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000105000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000090000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000105000
    target: AD-VAT@u0000105000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000105000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000105000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000105000
    target: AD-VAT@u0000120000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000105000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000120000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000105000
    target: AD-VAT@u0000135000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000105000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000135000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000105000
    target: AD-VAT@u0000150000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000105000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000150000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000105000
    target: BR-Ram@seed1
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000105000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000105000
    target: BR-Ram@seed2
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000105000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed2/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000105000
    target: BR-Ram@seed3
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000105000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed3/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000105000
    target: BR-Nav@seed1
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000105000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000105000
    target: BR-Nav@seed2
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000105000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed2/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000105000
    target: BR-Nav@seed3
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000105000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed3/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000105000
    target: BR-AD-VAT@seed1
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000105000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000105000
    target: BR-AD-VAT@seed2
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000105000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed2/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000105000
    target: BR-AD-VAT@seed3
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000105000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed3/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000120000
    target: Ram
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000120000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: rambler
        hold_min: 1
        hold_max: 9
        sequence_prob: 0
        hold_overlap: false
        first_sequence: false
      episode:
        max_steps: 500
        lost_steps: 10
        lost_rule: distance
        lost_distance: 6
        lost_reward: -0.99
      plugins: []
  - tracker: AD-VAT@u0000120000
    target: Nav
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000120000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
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
  - tracker: AD-VAT@u0000120000
    target: AD-VAT
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000120000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/paper_2d/AD-VAT/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000120000
    target: AD-VAT@u0000015000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000120000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000015000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000120000
    target: AD-VAT@u0000030000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000120000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000030000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000120000
    target: AD-VAT@u0000045000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000120000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000045000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000120000
    target: AD-VAT@u0000060000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000120000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000060000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000120000
    target: AD-VAT@u0000075000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000120000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000075000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000120000
    target: AD-VAT@u0000090000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000120000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000090000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000120000
    target: AD-VAT@u0000105000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000120000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000105000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000120000
    target: AD-VAT@u0000120000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000120000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000120000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000120000
    target: AD-VAT@u0000135000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000120000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000135000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000120000
    target: AD-VAT@u0000150000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000120000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000150000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000120000
    target: BR-Ram@seed1
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000120000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000120000
    target: BR-Ram@seed2
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000120000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed2/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000120000
    target: BR-Ram@seed3
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000120000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed3/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000120000
    target: BR-Nav@seed1
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000120000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000120000
    target: BR-Nav@seed2
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000120000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed2/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000120000
    target: BR-Nav@seed3
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000120000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed3/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000120000
    target: BR-AD-VAT@seed1
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000120000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000120000
    target: BR-AD-VAT@seed2
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000120000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed2/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000120000
    target: BR-AD-VAT@seed3
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000120000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed3/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000135000
    target: Ram
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000135000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: rambler
        hold_min: 1
        hold_max: 9
        sequence_prob: 0
        hold_overlap: false
        first_sequence: false
      episode:
        max_steps: 500
        lost_steps: 10
        lost_rule: distance
        lost_distance: 6
        lost_reward: -0.99
      plugins: []
  - tracker: AD-VAT@u0000135000
    target: Nav
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000135000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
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
  - tracker: AD-VAT@u0000135000
    target: AD-VAT
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000135000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/paper_2d/AD-VAT/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000135000
    target: AD-VAT@u0000015000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000135000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000015000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000135000
    target: AD-VAT@u0000030000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000135000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000030000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000135000
    target: AD-VAT@u0000045000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000135000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000045000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000135000
    target: AD-VAT@u0000060000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000135000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000060000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000135000
    target: AD-VAT@u0000075000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000135000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000075000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000135000
    target: AD-VAT@u0000090000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000135000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000090000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000135000
    target: AD-VAT@u0000105000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000135000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000105000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000135000
    target: AD-VAT@u0000120000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000135000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000120000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000135000
    target: AD-VAT@u0000135000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000135000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000135000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000135000
    target: AD-VAT@u0000150000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000135000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000150000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000135000
    target: BR-Ram@seed1
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000135000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000135000
    target: BR-Ram@seed2
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000135000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed2/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000135000
    target: BR-Ram@seed3
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000135000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed3/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000135000
    target: BR-Nav@seed1
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000135000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000135000
    target: BR-Nav@seed2
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000135000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed2/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000135000
    target: BR-Nav@seed3
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000135000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed3/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000135000
    target: BR-AD-VAT@seed1
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000135000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000135000
    target: BR-AD-VAT@seed2
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000135000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed2/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000135000
    target: BR-AD-VAT@seed3
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000135000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed3/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000150000
    target: Ram
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000150000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: rambler
        hold_min: 1
        hold_max: 9
        sequence_prob: 0
        hold_overlap: false
        first_sequence: false
      episode:
        max_steps: 500
        lost_steps: 10
        lost_rule: distance
        lost_distance: 6
        lost_reward: -0.99
      plugins: []
  - tracker: AD-VAT@u0000150000
    target: Nav
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000150000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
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
  - tracker: AD-VAT@u0000150000
    target: AD-VAT
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000150000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/paper_2d/AD-VAT/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000150000
    target: AD-VAT@u0000015000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000150000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000015000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000150000
    target: AD-VAT@u0000030000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000150000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000030000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000150000
    target: AD-VAT@u0000045000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000150000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000045000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000150000
    target: AD-VAT@u0000060000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000150000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000060000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000150000
    target: AD-VAT@u0000075000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000150000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000075000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000150000
    target: AD-VAT@u0000090000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000150000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000090000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000150000
    target: AD-VAT@u0000105000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000150000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000105000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000150000
    target: AD-VAT@u0000120000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000150000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000120000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000150000
    target: AD-VAT@u0000135000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000150000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000135000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000150000
    target: AD-VAT@u0000150000
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000150000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/advat_s1/snapshots/u0000150000.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000150000
    target: BR-Ram@seed1
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000150000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000150000
    target: BR-Ram@seed2
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000150000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed2/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000150000
    target: BR-Ram@seed3
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000150000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Ram/seed3/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000150000
    target: BR-Nav@seed1
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000150000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000150000
    target: BR-Nav@seed2
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000150000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed2/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000150000
    target: BR-Nav@seed3
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000150000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/Nav/seed3/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000150000
    target: BR-AD-VAT@seed1
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000150000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed1/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000150000
    target: BR-AD-VAT@seed2
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000150000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed2/best.ckpt
        network: ""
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
  - tracker: AD-VAT@u0000150000
    target: BR-AD-VAT@seed3
    scenario: Block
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
        checkpoint: runs/advat_s1/snapshots/u0000150000.ckpt
        network: ""
        tracker_aware: false
        trp: false
        trp_weight: 1
        lr: 0.001
        entropy: 0.01
        greedy: true
        label: ""
      target:
        policy: a3c
        checkpoint: runs/exploit_2d/train/AD-VAT/seed3/best.ckpt
        network: ""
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
