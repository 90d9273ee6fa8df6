config: /work/runs/t1-src/configs/advat_2d.yaml
overrides:
  - validation.episodes=20
  - validation.every=1000
  - reward.mu=9.99662814539
  - target.entropy=0.19450407906
  - learner.seed=2
  - learner.workers=1
  - learner.global_updates=10000
