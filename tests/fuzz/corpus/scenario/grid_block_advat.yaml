# AD-VAT training on 2D block maps (paper 3, 4.3): tracker and target both learn.
# The target is tracker-aware (sees the tracker's observation and action, eq. 7) and has the
# tracker-reward predictor; the reward is the partial zero-sum reward. These are the three
# ablation axes: target.tracker_aware, target.trp, reward.name (pzr | zero_sum).
world:
  name: gridworld
  map: block
reward:
  name: pzr
tracker:
  policy: a3c
  network: tracker_2d     # reference code: conv16/s2, conv32/s2, FC256, LSTM128
target:
  policy: a3c
  network: target_2d
  tracker_aware: true
  trp: true
  entropy: 0.2            # paper: lambda_2 = 0.2 in 2D
episode:
  max_steps: 500
  # lost_steps from the profile: paper 10 consecutive steps with rho > rho_max, code 11
