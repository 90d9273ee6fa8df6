# 3D training room (paper 4.1, "DR Room"): plain floor and walls whose textures and lights
# are randomised at every reset (domain randomisation); target: Rambler (Ram, paper 4.2).
# The reward is the partial zero-sum reward with Table 2's 3D parameters (rho* 2.5 m,
# rho_max 5 m, theta_max 90 deg), applied automatically for an odeworld.
# The tracker is the privileged oracle, a reference only: it approaches the target (A*, or
# straight at it when in sight) and keeps rho* = 2.5 m while facing it (oracle.standoff). Train a learned tracker with tracker.policy=a3c; evaluate one
# with tracker.checkpoint=RUN/best.ckpt.
world:
  name: odeworld
  scene: dr_room
  randomize: true       # new textures and lights every episode
reward:
  name: pzr             # 3D row of Table 2
tracker:
  policy: oracle
target:
  policy: rambler       # a random action held 1-20 steps (3D reference code)
episode:
  max_steps: 500        # paper: 500 steps
  lost_rule: reward     # 3D reference code: a step is lost when the tracker reward <= -0.99
  lost_steps: 20        # ... for 20 consecutive steps
