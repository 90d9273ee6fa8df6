config: /work/runs/src/configs/advat_2d.yaml
overrides:
  - profile=code
  - learner.seed=1
  - learner.workers=1
