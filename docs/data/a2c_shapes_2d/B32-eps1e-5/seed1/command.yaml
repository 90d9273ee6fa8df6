config: /work/main/configs/advat_2d_a2c.yaml
overrides:
  - learner.num_envs=32
  - learner.adam_eps=0.00001
  - learner.global_updates=1600
  - validation.every=64
  - test.scenarios=[]
  - learner.seed=1
  - learner.workers=1
