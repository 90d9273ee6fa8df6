config: configs/advat_2d.yaml
overrides:
  - learner.seed=1
  - learner.workers=1
  - learner.snapshot_every=15000
