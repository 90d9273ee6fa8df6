config: /work/runs/t1-src/configs/nav_2d.yaml
overrides:
  - learner.seed=2
  - learner.workers=1
