config: /work/runs/src5/configs/advat_2d.yaml
overrides:
  - learner.seed=5
  - learner.workers=2
