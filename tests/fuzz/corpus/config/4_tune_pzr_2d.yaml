description: PZR mu and target entropy weight, 2D
run:
  config: advat_2d.yaml
  overrides: [validation.episodes=20, validation.every=1000]
seeds: 2
fields:
  reward.mu: {min: 0.1, max: 10, start: 1, log: true}
  target.entropy: {min: 0.01, max: 1, start: 0.2, log: true}
objective: auc_val_ar
maximize: true
algorithm: LN_BOBYQA
points: 12
minutes: 0
seed: 1
#--
validation.episodes=5
