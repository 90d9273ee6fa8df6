config: /work/runs/t1-src/configs/ram_2d.yaml
overrides:
  - learner.seed=1
  - learner.workers=1
