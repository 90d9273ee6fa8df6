config: /work/runs/src5/configs/advat_2d.yaml
overrides:
  - learner.seed=4
  - learner.workers=2
