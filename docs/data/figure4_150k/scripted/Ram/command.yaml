config: /work/runs/advat-fig4/src/configs/ram_3d.yaml
overrides:
  - learner.workers=2
