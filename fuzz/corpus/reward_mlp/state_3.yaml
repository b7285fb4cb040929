format: cassie_irl_mlp_v1
kind: reward
input: state
obs_dim: 3
act_dim: 1
layers:
  - activation: linear
    weights:
      - [-0.0318, -0.0148, 0.00982]
    bias: [0.0087]
