config: /work/main/configs/advat_2d_a2c.yaml
overrides:
  - learner.adam_eps=0.00001
  - learner.global_updates=400
  - validation.every=16
  - test.scenarios=[]
  - learner.seed=1
  - learner.workers=1
