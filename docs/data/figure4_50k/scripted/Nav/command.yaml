config: /work/runs/src/configs/nav_3d.yaml
overrides:
  - learner.workers=2
  - learner.global_updates=50000
