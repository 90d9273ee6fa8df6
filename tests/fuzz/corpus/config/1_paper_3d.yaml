# The paper's 3D experiment (section 4.5, figure 4): trackers trained in the DR Room against
# Ram, against Nav and with AD-VAT, then tested in the DR Room and the three unseen scenes
# (urban street, snow village, parking lot), 100 episodes each. The full budget takes ~4 h of
# training on 2 quiet AMD EPYC AVX-512 cores (Ram and Nav ~55 min each at ~900 env steps/s,
# AD-VAT ~2.2 h at ~390; on 2 Intel Xeon Ice Lake cores AD-VAT trains at ~165, ~5 h) plus
# ~6 min of testing (3 trackers x 7 settings x 100 episodes, played --workers at a time); run it
# in pieces, rerunning the same command continues the interrupted run (the training or the
# testing):
#   advat experiment configs/paper_3d.yaml --workers 2 --time-limit 170 --out runs/paper_3d
#   advat experiment configs/paper_3d.yaml --budget 2000 --workers 2 --out runs/paper_3d_short
# or in parts on machines that share no disk, then put together (docs/cluster.md):
#   advat experiment configs/paper_3d.yaml --only Ram,Nav --workers 2 --out runs/fig4_scripted
#   advat experiment configs/paper_3d.yaml --only AD-VAT --workers 2 --out runs/fig4_advat
#   advat combine runs/fig4 runs/fig4_scripted runs/fig4_advat
# The full-budget result and how it reads against the paper: docs/results.md, "Figure 4 (3D)
# at the paper's budget" (its CSV in docs/data/figure4_150k/).
description: figure 4, 3D
runs:
  Ram: ram_3d.yaml
  Nav: nav_3d.yaml
  AD-VAT: advat_3d.yaml
evaluate:
  episodes: 100
  settings:
    - {map: DR-Room, target: Nav, scenario: ../scenarios/ode_dr_room.yaml}
    - {map: Urban, target: Nav, scenario: ../scenarios/ode_urban_street_nav.yaml}
    - {map: Urban, target: Ram, scenario: ../scenarios/ode_urban_street_ram.yaml}
    - {map: Snow, target: Nav, scenario: ../scenarios/ode_snow_village_nav.yaml}
    - {map: Snow, target: Ram, scenario: ../scenarios/ode_snow_village_ram.yaml}
    - {map: Parking, target: Nav, scenario: ../scenarios/ode_parking_lot_nav.yaml}
    - {map: Parking, target: Ram, scenario: ../scenarios/ode_parking_lot_ram.yaml}
