description: >
  3D tracker (paper 4.3): four blocks of conv + maxpool 2 + ReLU on an 80x80 grey image
  (80 -> 40 -> 19 -> 9 -> 4, 4x4x64 = 1024 features), LSTM 256, actor and critic.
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
lstm: 256
