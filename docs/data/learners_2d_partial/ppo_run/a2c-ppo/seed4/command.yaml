config: /work/runs/src5/configs/advat_2d_a2c.yaml
overrides:
  - learner.algorithm=ppo
  - learner.ppo_epochs=4
  - learner.ppo_minibatches=16
  - learner.seed=4
  - learner.workers=2
