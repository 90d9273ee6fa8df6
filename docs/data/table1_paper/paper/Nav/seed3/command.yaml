config: /work/runs/t1-src/configs/nav_2d.yaml
overrides:
  - learner.seed=3
  - learner.workers=1
