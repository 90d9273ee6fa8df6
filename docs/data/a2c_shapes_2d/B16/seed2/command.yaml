config: /work/main/configs/advat_2d_a2c.yaml
overrides:
  - learner.num_envs=16
  - learner.global_updates=3200
  - validation.every=128
  - test.scenarios=[]
  - learner.seed=2
  - learner.workers=1
