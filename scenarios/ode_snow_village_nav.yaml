# 3D test scene (paper 4.1): a snowy village, 24 x 24 m, bumpy snowfield, cabins, trees
# and bushes that occlude the target, falling snow.
# Target: Navigator (Nav, paper 4.2). The scene keeps its fixed palette and lights (no domain
# randomisation): the tracker is tested on looks it never trained on.
# The reward is the partial zero-sum reward with Table 2's 3D parameters, applied
# automatically for an odeworld.
# The tracker is the privileged oracle, a reference only: it approaches the target (A*, or
# straight at it when in sight) and keeps rho* = 2.5 m while facing it (oracle.standoff). Evaluate a learned tracker with
# tracker.checkpoint=RUN/best.ckpt.
world:
  name: odeworld
  scene: snow_village
  randomize: false      # the scene's own textures and lights
reward:
  name: pzr             # 3D row of Table 2
tracker:
  policy: oracle
target:
  policy: navigator
episode:
  max_steps: 500        # paper: 500 steps
  lost_rule: reward     # 3D reference code: a step is lost when the tracker reward <= -0.99
  lost_steps: 20        # ... for 20 consecutive steps
