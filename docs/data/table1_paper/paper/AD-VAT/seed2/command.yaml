config: /work/runs/t1-src/configs/advat_2d.yaml
overrides:
  - learner.seed=2
  - learner.workers=1
