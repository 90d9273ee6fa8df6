# AD-VAT training in the 3D DR Room (paper 3, 4.3): tracker and target both learn, with
# textures and lights randomised at every reset. The target is tracker-aware (it sees the
# tracker's observation and action, eq. 7) and has the tracker-reward predictor; the reward
# is the partial zero-sum reward with Table 2's 3D parameters (applied automatically).
# Adam's learning rate defaults to the paper's 1e-4 in 3D.
world:
  name: odeworld
  scene: dr_room
  randomize: true       # domain randomisation
reward:
  name: pzr             # 3D row of Table 2
tracker:
  policy: a3c
  network: tracker_3d   # 4 x (conv + maxpool + relu) on 80x80 grey, LSTM 256
target:
  policy: a3c
  network: target_3d    # the same encoder, weights shared, on both views; FC 256; LSTM 256
  tracker_aware: true
  trp: true
  entropy: 0.05         # paper: lambda_2 = 0.05 in 3D
episode:
  max_steps: 500        # paper: 500 steps
  lost_rule: reward     # 3D reference code: a step is lost when the tracker reward <= -0.99
  lost_steps: 20        # ... for 20 consecutive steps
