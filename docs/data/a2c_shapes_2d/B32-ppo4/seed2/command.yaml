config: /work/main/configs/advat_2d_a2c.yaml
overrides:
  - learner.num_envs=32
  - learner.algorithm=ppo
  - learner.ppo_epochs=4
  - learner.global_updates=1600
  - validation.every=64
  - test.scenarios=[]
  - learner.seed=2
  - learner.workers=1
