config: /work/runs/t1-src/configs/advat_2d.yaml
overrides:
  - validation.episodes=20
  - validation.every=1000
  - reward.mu=5.19693648053
  - target.entropy=0.127987045416
  - learner.seed=1
  - learner.workers=1
  - learner.global_updates=10000
