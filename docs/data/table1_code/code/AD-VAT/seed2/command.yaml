config: /work/runs/src/configs/advat_2d.yaml
overrides:
  - profile=code
  - learner.seed=2
  - learner.workers=1
