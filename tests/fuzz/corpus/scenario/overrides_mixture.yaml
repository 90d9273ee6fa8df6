# 2D grid, block maps (paper 4.1), target: Navigator (Nav) (paper 4.2).
# The tracker is the privileged oracle (A* toward the target), a reference upper bound;
# evaluate a learned tracker with tracker.policy=a3c tracker.checkpoint=RUN/best.ckpt.
world:
  name: gridworld
  map: block            # obstacle ratio r drawn at every reset (fixed_ratio: -1)
reward:
  name: pzr            # partial zero-sum reward, Table 2 2D defaults
tracker:
  policy: oracle
target:
  policy: navigator
episode:
  max_steps: 500
  # lost_steps from the profile: paper 10 consecutive steps with rho > rho_max, code 11
#--
target.policy=mixture
target.members=[{policy: random}, {policy: still}]
target.weights=[1, 2]
reward.name=zero_sum
