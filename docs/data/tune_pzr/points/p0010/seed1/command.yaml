config: /work/runs/t1-src/configs/advat_2d.yaml
overrides:
  - validation.episodes=20
  - validation.every=1000
  - reward.mu=4.33562681934
  - target.entropy=0.169669148344
  - learner.seed=1
  - learner.workers=1
  - learner.global_updates=10000
