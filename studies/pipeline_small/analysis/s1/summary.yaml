# reward analysis (analyse_reward; include/cassie_irl/analysis/reward_analysis.h)
command: /work/pipe_bin/analyse_reward /work/main/results/pipeline/small/irl_bags/s1.bag --reward /work/main/results/pipeline/small/ipmd/s1/reward_mlp.yaml --trajectory /work/main/results/pipeline/small/gait/walk.traj --env /work/main/results/pipeline/small/gait/imitation.yaml --out /work/main/results/pipeline/small/analysis/s1 --epochs 400 --baseline mean --mixer qmix --seed 0
commit: 92ff395+dirty
machine: 2 cores, 23 GiB, AMD EPYC
bag: /work/main/results/pipeline/small/irl_bags/s1.bag
reward:
  file: /work/main/results/pipeline/small/ipmd/s1/reward_mlp.yaml
  version: 4
vdn_file: /work/main/results/pipeline/small/analysis/s1/vdn.pt
samples: 1191
episodes: 12
r_theta: {mean: -3.789248014525151, std: 9.7431857394495491, min: -27.168730051576738, max: 19.857398259942062}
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
  seconds: 5.578361288
  train: {r2: 0.99653415385090982, rmse: 0.57924789190497517}
  train_samples: 840
  holdout_random: {r2: 0.99570948563263506, rmse: 0.60900890639234895}  # a random split of the fitted episodes' steps: optimistic, neighbouring steps are alike
  holdout_random_samples: 210
  holdout_episodes:  # whole episodes left out of the fit
    episodes: 2
    samples: 141
    r2: 0.99698421757063382
    rmse: 0.53210246200272837
  all_samples: {r2: 0.99646516612027647, rmse: 0.57927593415104539}
attribution:
  method: integrated_gradients
  quadrature: gausslegendre
  steps: 50
  baseline: mean
  baseline_output: -16.468353271484375
  completeness:
    abs_delta: {median: 0.0009765625, p90: 0.0033369064331054688, max: 0.005260467529296875}
    relative: {median: 0.00011027797121970008, p90: 0.00061169526454093776, max: 0.019664903850801968}
    within_1pct: 0.99076406381192272
top_groups:
  - {name: state, mean_abs: 23.976404971681642, mean: 3.0491218023849065}
  - {name: com_to_feet_center, mean_abs: 20.661257264546041, mean: 1.5989706900117779}
  - {name: leg_pitch, mean_abs: 19.745961614506747, mean: 1.2117993827849802}
  - {name: pelvis_pitch, mean_abs: 12.459812936039155, mean: -0.96339791750427461}
  - {name: foot_force, mean_abs: 10.55780150978431, mean: -1.1385560607729992}
top_dimensions:
  - {name: leg_pitch.right, mean_abs: 22.288852827137102, mean: 1.4054916609269446}
  - {name: com_to_feet_center.sagittal, mean_abs: 15.976801630056375, mean: 0.88887509258227826}
  - {name: com_to_feet_center.vertical, mean_abs: 13.508672811322409, mean: 1.0213165181109527}
  - {name: pelvis_pitch, mean_abs: 12.459812936039155, mean: -0.96339791750427461}
  - {name: state.right_shin, mean_abs: 12.254914874834963, mean: -0.3096639602957254}
  - {name: state.left_hip_yaw, mean_abs: 9.7795196483857882, mean: -0.074745737585472927}
  - {name: com_to_feet_center.lateral, mean_abs: 9.1024656747440442, mean: -0.31122092068145296}
  - {name: state.left_foot, mean_abs: 8.4662759043182483, mean: -0.34511906069982562}
gait_events:
  left_touchdown: 45
  left_liftoff: 45
  right_touchdown: 57
  right_liftoff: 45
  touchdown_force: 50
  liftoff_force: 20
  min_samples: 1
seconds: {read: 0.048804387999999997, features: 0.019700186000000001, fit: 5.5863721350000004, attribution: 1.874170602, total: 8.2128715460000006}
