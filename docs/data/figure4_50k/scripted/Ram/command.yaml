config: /work/runs/src/configs/ram_3d.yaml
overrides:
  - learner.workers=2
  - learner.global_updates=50000
