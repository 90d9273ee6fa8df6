description: >
  Tracker-aware 2D target (reference code): the conv stack, weights shared, on its own and
  on the tracker's observation; both features concatenated -> FC 256 + ReLU; the tracker's
  action (one-hot) through a linear layer added to that; LSTM 128; actor, critic and the
  tracker-reward predictor (TRP).
encoder:
  - {conv: 16, kernel: 3, stride: 2, padding: 1}
  - relu
  - {conv: 32, kernel: 3, stride: 2, padding: 1}
  - relu
tracker_aware: true
body:
  - {fc: 256}
  - relu
lstm: 128
trp: true
