config: configs/advat_2d_a2c.yaml
overrides:
  - learner.seed=2
  - learner.workers=2
