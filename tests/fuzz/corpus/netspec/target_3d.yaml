description: >
  Tracker-aware 3D target: the 3D tracker's encoder (four blocks of conv + maxpool 2 + ReLU
  on an 80x80 image, 4x4x64 = 1024 features), weights shared, on its own and on the
  tracker's observation; both features concatenated -> FC 256 + ReLU; the tracker's action
  (one-hot) through a linear layer added to that; LSTM 256; actor, critic and the
  tracker-reward predictor (TRP).
encoder:
  - {conv: 32, kernel: 5, stride: 1, padding: 2}
  - maxpool
  - relu
  - {conv: 32, kernel: 5, stride: 1, padding: 1}
  - maxpool
  - relu
  - {conv: 64, kernel: 4, stride: 1, padding: 1}
  - maxpool
  - relu
  - {conv: 64, kernel: 3, stride: 1, padding: 1}
  - maxpool
  - relu
tracker_aware: true
body:
  - {fc: 256}
  - relu
lstm: 256
trp: true
