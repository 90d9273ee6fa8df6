# 3D training in the DR Room with the Rambler target (paper 4.5). The paper trains with 4 workers; the
# 3D networks cost ~13 ms per env step on one core, so the paper's budget takes days here:
#   advat train configs/ram_3d.yaml --budget 2000 --workers 2 --out runs/ram_3d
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
