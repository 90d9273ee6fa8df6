# The reference code's fixed-ratio "v1" variant of grid_maze_ram.yaml: r = 0.02.
world:
  name: gridworld
  map: maze
  fixed_ratio: 0.02
reward:
  name: pzr
tracker:
  policy: oracle
target:
  policy: rambler
episode:
  max_steps: 500
  # lost_steps from the profile: paper 10 consecutive steps with rho > rho_max, code 11
