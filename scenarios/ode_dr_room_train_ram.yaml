# Baseline training in the 3D DR Room: only the tracker learns, against the scripted
# rambler target (paper 4.2, 4.5).
world:
  name: odeworld
  scene: dr_room
  randomize: true
reward:
  name: pzr
tracker:
  policy: a3c
  network: tracker_3d
target:
  policy: rambler
episode:
  max_steps: 500
  lost_rule: reward
  lost_steps: 20
