config: /work/runs/t1-src/configs/advat_2d.yaml
overrides:
  - validation.episodes=20
  - validation.every=1000
  - reward.mu=3.97979579864
  - target.entropy=0.146418952871
  - learner.seed=2
  - learner.workers=1
  - learner.global_updates=10000
