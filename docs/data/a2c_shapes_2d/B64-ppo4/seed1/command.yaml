config: /work/main/configs/advat_2d_a2c.yaml
overrides:
  - learner.num_envs=64
  - learner.algorithm=ppo
  - learner.ppo_epochs=4
  - learner.global_updates=800
  - validation.every=32
  - test.scenarios=[]
  - learner.seed=1
  - learner.workers=1
