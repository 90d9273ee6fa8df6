# 3D training in the DR Room with AD-VAT (tracker and tracker-aware target learn together)
# (paper 4.5). The paper trains with 4 workers. On a 2-core AMD EPYC AVX-512 machine (2 workers)
# both networks train at ~390 env steps/s (50K updates in 43 min), so the paper's 150K updates
# (~3M env steps) take ~2.2 h (~5 h on 2 Intel Xeon Ice Lake cores, at ~165 env steps/s):
#   advat train configs/advat_3d.yaml --workers 2 --time-limit 120 --out runs/advat_3d   # then --resume
description: 3D DR Room training, AD-VAT (tracker and tracker-aware target learn together)
scenario: ../scenarios/ode_dr_room_advat.yaml
learner:
  name: a3c
  workers: 4
  global_updates: 150000
validation:
  scenario: ../scenarios/ode_dr_room.yaml   # DR Room with the Nav target, greedy
  episodes: 20
  every: 1000
