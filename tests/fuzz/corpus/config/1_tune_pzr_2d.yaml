# Tunes AD-VAT's PZR penalty mu (paper eq. 6) and the learning target's entropy weight with
# NLopt, on short trainings: each point trains 2 seeds, scored by the mean area under their
# validation curves (auc_val_ar, docs/csv.md). Points and trials resume after a stop.
#   advat tune configs/tune_pzr_2d.yaml --budget 5000 --jobs 2 --workers 1 --out runs/tune_pzr
description: PZR mu and target entropy weight, 2D
run:
  config: advat_2d.yaml
  overrides: [validation.episodes=20, validation.every=1000]
seeds: 2
fields:
  reward.mu: {min: 0.1, max: 10, start: 1, log: true}
  target.entropy: {min: 0.01, max: 1, start: 0.2, log: true}
objective: auc_val_ar
maximize: true
algorithm: LN_BOBYQA   # or LN_SBPLX, LN_COBYLA, GN_DIRECT_L, GN_CRS2_LM, GN_ISRES
points: 12
minutes: 0             # a wall-time budget of the search, 0: none
seed: 1                # nlopt::srand
