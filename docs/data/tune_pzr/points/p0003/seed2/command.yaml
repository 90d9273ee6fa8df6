config: /work/runs/t1-src/configs/advat_2d.yaml
overrides:
  - validation.episodes=20
  - validation.every=1000
  - reward.mu=0.316227766017
  - target.entropy=0.2
  - learner.seed=2
  - learner.workers=1
  - learner.global_updates=10000
