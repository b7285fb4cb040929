# reward analysis (analyse_reward; include/cassie_irl/analysis/reward_analysis.h)
command: ./catkin_ws/devel/lib/cassie_irl/analyse_reward results/demos/irl.bag --reward config/rewards/reward_mlp.yaml --baseline mean --epochs 400 --out results/analysis_irl_mean
commit: 990571d+dirty
machine: 2 cores, 23 GiB, AMD EPYC
bag: /work/main/results/demos/irl.bag
reward:
  file: /work/main/config/rewards/reward_mlp.yaml
  version: 9
vdn_file: /work/main/results/analysis_irl_mean/vdn.pt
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
  seconds: 3.7249262480000001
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
  baseline: mean
  baseline_output: -29.989566802978516
  completeness:
    abs_delta: {median: 0.001056671142578125, p90: 0.0026493072509765625, max: 0.0057220458984375}
    relative: {median: 5.9717673486775102e-05, p90: 0.00018356785858156724, max: 0.00069630017210101319}
    within_1pct: 1
top_groups:
  - {name: com_to_feet_center, mean_abs: 29.754575450541452, mean: 3.7366024679411201}
  - {name: state, mean_abs: 28.334778101183765, mean: 3.3535620339927847}
  - {name: leg_pitch, mean_abs: 16.929418913861738, mean: 4.051632912242785}
  - {name: foot_pitch, mean_abs: 15.991359091717749, mean: 0.056588208843022583}
  - {name: action, mean_abs: 12.19394348202237, mean: 11.58095605025439}
top_dimensions:
  - {name: com_to_feet_center.vertical, mean_abs: 19.985513459858485, mean: -0.83702018562238667}
  - {name: com_to_feet_center.sagittal, mean_abs: 19.649147441759705, mean: 2.6172064017504453}
  - {name: foot_pitch.left, mean_abs: 18.301800687350333, mean: 0.16184378150850534}
  - {name: leg_pitch.right, mean_abs: 17.545622961036862, mean: 1.1801450180634856}
  - {name: state.left_foot, mean_abs: 10.516340244901366, mean: 0.55940152558963741}
  - {name: state.left_hip_yaw, mean_abs: 9.1077232704451312, mean: 0.029593645944260061}
  - {name: foot_force.left, mean_abs: 7.8029144348885167, mean: 0.84356215114530642}
  - {name: state.right_shin, mean_abs: 7.4198611667752266, mean: -0.87379801310598848}
gait_events:
  left_touchdown: 45
  left_liftoff: 42
  right_touchdown: 45
  right_liftoff: 45
  touchdown_force: 50
  liftoff_force: 20
  min_samples: 1
seconds: {read: 0.042627879, features: 0.015360485, fit: 3.7336556789999999, attribution: 2.792027848, total: 7.177836611}
