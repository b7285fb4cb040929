format: cassie_irl_mlp_v1
kind: reward
input: state_action
obs_dim: 2
act_dim: 1
version: 3
layers:
  - activation: relu
    weights:
      - [-0.0136, 0.00505, -0.0606]
      - [-0.0447, -0.053, -0.0112]
      - [-0.0722, -0.0946, 0.0904]
    bias: [0.094, -0.0924, 0.0786]
  - activation: linear
    weights:
      - [-0.041, 0.00705, 0.00287]
    bias: [-0.0841]
