# A tiny tune for the tests: 3 points of an integer field, one seed each, 60 updates.
description: tiny tune (tests)
run:
  config: ../../configs/quick_2d.yaml
  overrides: [validation.episodes=3, validation.every=30]
seeds: 1
fields:
  learner.rollout_steps: {min: 5, max: 40, start: 20, integer: true}
objective: auc_val_ar
algorithm: GN_DIRECT_L
points: 3
seed: 2
