description: >
  2D tracker of the reference code: two stride-2 convs (13x13 -> 7x7 -> 4x4x32 = 512),
  FC 256 + ReLU, LSTM 128, actor and critic.
encoder:
  - {conv: 16, kernel: 3, stride: 2, padding: 1}
  - relu
  - {conv: 32, kernel: 3, stride: 2, padding: 1}
  - relu
  - {fc: 256}
  - relu
lstm: 128
