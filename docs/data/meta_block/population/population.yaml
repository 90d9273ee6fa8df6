description: "advat population /work/runs/advat_s1: every tracker snapshot x every target snapshot"
episodes: 50
seed: 1
scenarios:
  - {label: train, scenario: /work/runs/advat_s1/population/scenario.yaml}
trackers:
  - {label: u0000015000, checkpoint: /work/runs/advat_s1/snapshots/u0000015000.ckpt}
  - {label: u0000030000, checkpoint: /work/runs/advat_s1/snapshots/u0000030000.ckpt}
  - {label: u0000045000, checkpoint: /work/runs/advat_s1/snapshots/u0000045000.ckpt}
  - {label: u0000060000, checkpoint: /work/runs/advat_s1/snapshots/u0000060000.ckpt}
  - {label: u0000075000, checkpoint: /work/runs/advat_s1/snapshots/u0000075000.ckpt}
  - {label: u0000090000, checkpoint: /work/runs/advat_s1/snapshots/u0000090000.ckpt}
  - {label: u0000105000, checkpoint: /work/runs/advat_s1/snapshots/u0000105000.ckpt}
  - {label: u0000120000, checkpoint: /work/runs/advat_s1/snapshots/u0000120000.ckpt}
  - {label: u0000135000, checkpoint: /work/runs/advat_s1/snapshots/u0000135000.ckpt}
  - {label: u0000150000, checkpoint: /work/runs/advat_s1/snapshots/u0000150000.ckpt}
targets:
  - {label: u0000015000, checkpoint: /work/runs/advat_s1/snapshots/u0000015000.ckpt}
  - {label: u0000030000, checkpoint: /work/runs/advat_s1/snapshots/u0000030000.ckpt}
  - {label: u0000045000, checkpoint: /work/runs/advat_s1/snapshots/u0000045000.ckpt}
  - {label: u0000060000, checkpoint: /work/runs/advat_s1/snapshots/u0000060000.ckpt}
  - {label: u0000075000, checkpoint: /work/runs/advat_s1/snapshots/u0000075000.ckpt}
  - {label: u0000090000, checkpoint: /work/runs/advat_s1/snapshots/u0000090000.ckpt}
  - {label: u0000105000, checkpoint: /work/runs/advat_s1/snapshots/u0000105000.ckpt}
  - {label: u0000120000, checkpoint: /work/runs/advat_s1/snapshots/u0000120000.ckpt}
  - {label: u0000135000, checkpoint: /work/runs/advat_s1/snapshots/u0000135000.ckpt}
  - {label: u0000150000, checkpoint: /work/runs/advat_s1/snapshots/u0000150000.ckpt}
