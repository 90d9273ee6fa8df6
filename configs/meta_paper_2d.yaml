# The meta-game of docs/results.md ("How exploitable are the Table 1 trackers?"): the seed-1
# trackers of the paper-profile Table 1 and the AD-VAT run's snapshots against the scripted
# targets, the AD-VAT target, its snapshots and the best responses of exploit_paper_2d.yaml,
# on Block, 30 episodes per cell. Paths are relative to this file; the runs it reads:
#   advat experiment configs/paper_2d.yaml --jobs 2 --workers 1 --out runs/paper_2d
#   advat train configs/advat_2d.yaml learner.seed=1 learner.workers=1 \
#       learner.snapshot_every=15000 --out runs/advat_s1       # AD-VAT seed 1 again, with snapshots
#   advat exploit configs/exploit_paper_2d.yaml --budget 30000 --jobs 2 --workers 1 --out runs/exploit_2d
# then
#   advat crossplay configs/meta_paper_2d.yaml --jobs 2 --out runs/meta_block
#   advat nash runs/meta_block/payoff.csv --bootstrap 1000 \
#       --episodes-csv runs/meta_block/crossplay.csv --out runs/meta_block/nash
#   advat population runs/advat_s1 --episodes 50 --jobs 2    # the snapshots against each other
description: Table 1 trackers, AD-VAT snapshots and best responses on Block
episodes: 30
seed: 1
scenarios:
  - {label: Block, scenario: ../scenarios/grid_block_nav.yaml}
trackers:
  - {label: Ram, checkpoint: ../runs/paper_2d/Ram/seed1/best.ckpt}
  - {label: Nav, checkpoint: ../runs/paper_2d/Nav/seed1/best.ckpt}
  - {label: AD-VAT, checkpoint: ../runs/paper_2d/AD-VAT/seed1/best.ckpt}
  - {label: AD-VAT, checkpoint: "../runs/advat_s1/snapshots/*.ckpt"}
targets:
  - {label: Ram, policy: rambler}
  - {label: Nav, policy: navigator}
  - {label: AD-VAT, checkpoint: ../runs/paper_2d/AD-VAT/seed1/best.ckpt}
  - {label: AD-VAT, checkpoint: "../runs/advat_s1/snapshots/*.ckpt"}
  - {label: BR-Ram@seed1, checkpoint: ../runs/exploit_2d/train/Ram/seed1/best.ckpt}
  - {label: BR-Ram@seed2, checkpoint: ../runs/exploit_2d/train/Ram/seed2/best.ckpt}
  - {label: BR-Ram@seed3, checkpoint: ../runs/exploit_2d/train/Ram/seed3/best.ckpt}
  - {label: BR-Nav@seed1, checkpoint: ../runs/exploit_2d/train/Nav/seed1/best.ckpt}
  - {label: BR-Nav@seed2, checkpoint: ../runs/exploit_2d/train/Nav/seed2/best.ckpt}
  - {label: BR-Nav@seed3, checkpoint: ../runs/exploit_2d/train/Nav/seed3/best.ckpt}
  - {label: BR-AD-VAT@seed1, checkpoint: ../runs/exploit_2d/train/AD-VAT/seed1/best.ckpt}
  - {label: BR-AD-VAT@seed2, checkpoint: ../runs/exploit_2d/train/AD-VAT/seed2/best.ckpt}
  - {label: BR-AD-VAT@seed3, checkpoint: ../runs/exploit_2d/train/AD-VAT/seed3/best.ckpt}
