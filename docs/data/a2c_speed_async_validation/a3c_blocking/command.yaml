config: configs/advat_2d.yaml
overrides:
  - learner.workers=2
  - learner.global_updates=25600
