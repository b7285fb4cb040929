# reward analysis (analyse_reward; include/cassie_irl/analysis/reward_analysis.h)
command: /work/pipe_bin/analyse_reward /work/main/results/pipeline/small/irl_bags/s2.bag --reward /work/main/results/pipeline/small/ipmd/s2/reward_mlp.yaml --trajectory /work/main/results/pipeline/small/gait/walk.traj --env /work/main/results/pipeline/small/gait/imitation.yaml --out /work/main/results/pipeline/small/analysis/s2 --epochs 400 --baseline mean --mixer qmix --seed 0
commit: 92ff395+dirty
machine: 2 cores, 23 GiB, AMD EPYC
bag: /work/main/results/pipeline/small/irl_bags/s2.bag
reward:
  file: /work/main/results/pipeline/small/ipmd/s2/reward_mlp.yaml
  version: 4
vdn_file: /work/main/results/pipeline/small/analysis/s2/vdn.pt
samples: 1190
episodes: 13
r_theta: {mean: -3.7466523330161579, std: 9.191804762829058, min: -25.03445422964899, max: 18.567333027303338}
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
  seconds: 5.39204156
  train: {r2: 0.99612453294606429, rmse: 0.57180580898742084}
  train_samples: 784
  holdout_random: {r2: 0.99577044069149645, rmse: 0.60472964548341057}  # a random split of the fitted episodes' steps: optimistic, neighbouring steps are alike
  holdout_random_samples: 196
  holdout_episodes:  # whole episodes left out of the fit
    episodes: 3
    samples: 210
    r2: 0.9961139454628628
    rmse: 0.5681384772569229
  all_samples: {r2: 0.99606335746021557, rmse: 0.57671836569092971}
attribution:
  method: integrated_gradients
  quadrature: gausslegendre
  steps: 50
  baseline: mean
  baseline_output: -20.657243728637695
  completeness:
    abs_delta: {median: 0.0008983612060546875, p90: 0.0025577545166015625, max: 0.0060091018676757812}
    relative: {median: 5.8259563894467557e-05, p90: 0.00024205197654860681, max: 0.0050836072259674205}
    within_1pct: 1
top_groups:
  - {name: com_to_feet_center, mean_abs: 19.624830553067472, mean: 3.0153469226953082}
  - {name: state, mean_abs: 19.103753856902316, mean: 3.0989272797138563}
  - {name: leg_pitch, mean_abs: 18.061574034179959, mean: 3.1506192260930517}
  - {name: pelvis_pitch, mean_abs: 14.089553966642427, mean: 2.0994064648612207}
  - {name: foot_force, mean_abs: 12.607442310781947, mean: -1.9600501680613629}
top_dimensions:
  - {name: leg_pitch.left, mean_abs: 19.863849455018002, mean: 1.6434377336201547}
  - {name: leg_pitch.right, mean_abs: 15.399879968967758, mean: 1.507181492472897}
  - {name: pelvis_pitch, mean_abs: 14.089553966642427, mean: 2.0994064648612207}
  - {name: com_to_feet_center.sagittal, mean_abs: 13.078983079986411, mean: 1.0011160098204093}
  - {name: hip_yaw.left, mean_abs: 12.181212998538458, mean: -0.37623842313510031}
  - {name: state.left_hip_yaw, mean_abs: 10.902640037877219, mean: 0.32095809874414394}
  - {name: com_to_feet_center.vertical, mean_abs: 10.784719581614022, mean: 0.79637481530173482}
  - {name: foot_force.left, mean_abs: 9.9659765901059671, mean: -0.58870609020736042}
gait_events:
  left_touchdown: 49
  left_liftoff: 48
  right_touchdown: 49
  right_liftoff: 48
  touchdown_force: 50
  liftoff_force: 20
  min_samples: 1
seconds: {read: 0.049941474, features: 0.020956879000000001, fit: 5.4003811690000001, attribution: 2.4748134789999998, total: 8.5739379150000001}
