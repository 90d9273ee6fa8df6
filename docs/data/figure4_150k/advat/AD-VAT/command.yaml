config: /work/main/configs/advat_3d.yaml
overrides:
  - learner.workers=2
