format: cassie_irl_mlp_v1
trained_by: seed
layers:
  - activation: relu
    weights:
      - [0.0129, -0.028]
      - [0.0139, 0.086]
    bias: [0.0291, -0.019]
