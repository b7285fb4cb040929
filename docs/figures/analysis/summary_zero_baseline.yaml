# reward analysis (analyse_reward; include/cassie_irl/analysis/reward_analysis.h)
command: ./catkin_ws/devel/lib/cassie_irl/analyse_reward results/demos/irl.bag --reward config/rewards/reward_mlp.yaml --baseline zero --epochs 400 --out results/analysis_irl_zero
commit: 990571d+dirty
machine: 2 cores, 23 GiB, AMD EPYC
bag: /work/main/results/demos/irl.bag
reward:
  file: /work/main/config/rewards/reward_mlp.yaml
  version: 9
vdn_file: /work/main/results/analysis_irl_zero/vdn.pt
samples: 1200
episodes: 3
r_theta: {mean: -10.777221774893931, std: 9.6924642793649181, min: -22.229261534774267, max: 21.646988363334909}
features:
  dim: 45
  groups: [state, action, action_norm, leg_roll, leg_pitch, pelvis_pitch, hip_yaw, foot_pitch, foot_force, com_velocity, com_angular_momentum, com_to_feet_center]
model:
  mixer: qmix
  utility_hidden: [64, 64]
  utility_activation: elu
  embed: 32
  hypernet_hidden: 64
  hypernet_activation: elu
  mixing_weights: softplus
  seed: 0
fit:
  lr: 0.00029999999999999997
  batch: 256
  epochs: 400
  seconds: 4.6654698940000001
  train: {r2: 0.9684965693064076, rmse: 1.7443018408942206}
  train_samples: 640
  holdout_random: {r2: 0.92372937533417376, rmse: 2.5136415410920696}  # a random split of the fitted episodes' steps: optimistic, neighbouring steps are alike
  holdout_random_samples: 160
  holdout_episodes:  # whole episodes left out of the fit
    episodes: 1
    samples: 400
    r2: 0.96063873008318734
    rmse: 1.9229534004562758
  all_samples: {r2: 0.96063873846114156, rmse: 1.9229531958081991}
attribution:
  method: integrated_gradients
  quadrature: gausslegendre
  steps: 50
  baseline: zero
  baseline_output: -153.61616516113281
  completeness:
    abs_delta: {median: 0.0251007080078125, p90: 0.0630035400390625, max: 0.1224517822265625}
    relative: {median: 0.0001729756904327993, p90: 0.00044392972465470476, max: 0.00089301962663413141}
    within_1pct: 1
top_groups:
  - {name: com_to_feet_center, mean_abs: 54.973177633541781, mean: 54.876712882178978}
  - {name: com_velocity, mean_abs: 34.967195063002002, mean: 34.967195063002002}
  - {name: state, mean_abs: 32.725534151176902, mean: 25.183621131536121}
  - {name: pelvis_pitch, mean_abs: 14.176478516459465, mean: 14.174565404504538}
  - {name: action_norm, mean_abs: 13.786447705589234, mean: -10.626305583827197}
top_dimensions:
  - {name: state.right_tarsus, mean_abs: 63.532712745666501, mean: 63.532712745666501}
  - {name: com_to_feet_center.vertical, mean_abs: 52.967438613846895, mean: 52.820692441388964}
  - {name: state.left_tarsus, mean_abs: 38.959122886657717, mean: -38.959122886657717}
  - {name: com_velocity.sagittal, mean_abs: 33.049768073558809, mean: 33.049768073558809}
  - {name: state.right_foot, mean_abs: 28.75899713754654, mean: -28.75899713754654}
  - {name: state.left_foot, mean_abs: 22.534134397506715, mean: 22.534134397506715}
  - {name: state.right_hip_pitch, mean_abs: 16.18654679596424, mean: 16.18654679596424}
  - {name: pelvis_pitch, mean_abs: 14.176478516459465, mean: 14.174565404504538}
gait_events:
  left_touchdown: 45
  left_liftoff: 42
  right_touchdown: 45
  right_liftoff: 45
  touchdown_force: 50
  liftoff_force: 20
  min_samples: 1
seconds: {read: 0.053755933999999998, features: 0.015113105999999999, fit: 4.6767634439999997, attribution: 4.1370478500000001, total: 9.4567497580000008}
