# 3D training in the DR Room with the Navigator target (paper 4.5). The paper trains with 4 workers; the
# 3D networks cost ~13 ms per env step on one core, so the paper's budget takes days here:
#   advat train configs/nav_3d.yaml --budget 2000 --workers 2 --out runs/nav_3d
description: 3D DR Room training, the Navigator target
scenario: ../scenarios/ode_dr_room_train_nav.yaml
learner:
  name: a3c
  workers: 4
  global_updates: 150000
validation:
  scenario: ../scenarios/ode_dr_room.yaml   # DR Room with the Nav target, greedy
  episodes: 20
  every: 1000
