# Baseline training on 2D block maps: only the tracker learns, against the scripted
# navigator target (paper 4.2).
world:
  name: gridworld
  map: block
reward:
  name: pzr
tracker:
  policy: a3c
  network: tracker_2d
target:
  policy: navigator
episode:
  max_steps: 500
  # lost_steps from the profile: paper 10 consecutive steps with rho > rho_max, code 11
