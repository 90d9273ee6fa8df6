# 3D training in the DR Room with the Rambler target (paper 4.5). The paper trains with 4 workers.
# On a 2-core AVX-512 machine (2 workers) a tracker vs a scripted target trains at ~900 env
# steps/s (50K updates in 18 min), so the paper's 150K updates (~3M env steps) take ~55 min:
#   advat train configs/ram_3d.yaml --workers 2 --time-limit 120 --out runs/ram_3d   # then --resume
description: 3D DR Room training, the Rambler target
scenario: ../scenarios/ode_dr_room_train_ram.yaml
learner:
  name: a3c
  workers: 4
  global_updates: 150000
validation:
  scenario: ../scenarios/ode_dr_room.yaml   # DR Room with the Nav target, greedy
  episodes: 20
  every: 1000
