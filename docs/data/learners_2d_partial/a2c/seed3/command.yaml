config: configs/advat_2d_a2c.yaml
overrides:
  - learner.seed=3
  - learner.workers=2
