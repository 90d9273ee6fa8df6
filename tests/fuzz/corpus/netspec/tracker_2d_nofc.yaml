description: >
  2D tracker as the paper describes it (section 4.3): the conv features (4x4x32 = 512)
  go straight into the LSTM, no FC in between.
encoder:
  - {conv: 16, kernel: 3, stride: 2, padding: 1}
  - relu
  - {conv: 32, kernel: 3, stride: 2, padding: 1}
  - relu
lstm: 128
