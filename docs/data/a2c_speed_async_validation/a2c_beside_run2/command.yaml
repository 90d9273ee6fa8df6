config: configs/advat_2d_a2c.yaml
overrides:
  - learner.workers=2
  - learner.global_updates=200
