config: /work/runs/advat-fig4/src/configs/nav_3d.yaml
overrides:
  - learner.workers=2
