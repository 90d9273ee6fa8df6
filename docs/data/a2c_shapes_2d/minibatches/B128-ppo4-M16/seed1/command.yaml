config: /work/runs/src4/configs/advat_2d_a2c.yaml
overrides:
  - learner.algorithm=ppo
  - learner.ppo_epochs=4
  - learner.ppo_minibatches=16
  - learner.global_updates=400
  - validation.every=16
  - test.scenarios=[]
  - learner.seed=1
  - learner.workers=1
