# reward analysis (analyse_reward; include/cassie_irl/analysis/reward_analysis.h)
command: /work/pipe_bin/analyse_reward /work/main/results/pipeline/small/irl_bags/s0.bag --reward /work/main/results/pipeline/small/ipmd/s0/reward_mlp.yaml --trajectory /work/main/results/pipeline/small/gait/walk.traj --env /work/main/results/pipeline/small/gait/imitation.yaml --out /work/main/results/pipeline/small/analysis/s0 --epochs 400 --baseline mean --mixer qmix --seed 0
commit: 92ff395+dirty
machine: 2 cores, 23 GiB, AMD EPYC
bag: /work/main/results/pipeline/small/irl_bags/s0.bag
reward:
  file: /work/main/results/pipeline/small/ipmd/s0/reward_mlp.yaml
  version: 5
vdn_file: /work/main/results/pipeline/small/analysis/s0/vdn.pt
samples: 1197
episodes: 6
r_theta: {mean: -4.7746497133572943, std: 9.1615988896725327, min: -26.112489502999402, max: 19.9575405443261}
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
  seconds: 5.8150260969999996
  train: {r2: 0.98905973068737174, rmse: 0.97830252393161332}
  train_samples: 840
  holdout_random: {r2: 0.97894733376265153, rmse: 1.3052534995795979}  # a random split of the fitted episodes' steps: optimistic, neighbouring steps are alike
  holdout_random_samples: 210
  holdout_episodes:  # whole episodes left out of the fit
    episodes: 1
    samples: 147
    r2: 0.98714182360264136
    rmse: 0.92826756293966561
  all_samples: {r2: 0.98717642513418602, rmse: 1.0374706741992412}
attribution:
  method: integrated_gradients
  quadrature: gausslegendre
  steps: 50
  baseline: mean
  baseline_output: -19.709022521972656
  completeness:
    abs_delta: {median: 0.0007724761962890625, p90: 0.0027923583984375, max: 0.0061147212982177734}
    relative: {median: 5.5905267732416492e-05, p90: 0.00040838015272457758, max: 0.070086629982153481}
    within_1pct: 0.9949874686716792
top_groups:
  - {name: com_to_feet_center, mean_abs: 21.437506670374095, mean: 7.1512046822803432}
  - {name: state, mean_abs: 20.946435586392905, mean: 0.22137844541051549}
  - {name: leg_pitch, mean_abs: 15.991000601684579, mean: 5.5525844007137319}
  - {name: pelvis_pitch, mean_abs: 11.855344500738129, mean: -0.68185292507398099}
  - {name: foot_force, mean_abs: 11.300706432309116, mean: -1.1345265431698401}
top_dimensions:
  - {name: leg_pitch.right, mean_abs: 17.150947307059827, mean: 2.3796572220421188}
  - {name: com_to_feet_center.sagittal, mean_abs: 15.631728257669591, mean: 3.5893902237789272}
  - {name: state.right_shin, mean_abs: 12.994652711141329, mean: 0.37606843021902925}
  - {name: pelvis_pitch, mean_abs: 11.855344500738129, mean: -0.68185292507398099}
  - {name: foot_pitch.left, mean_abs: 9.5915784887602253, mean: -0.55844479570213512}
  - {name: state.left_foot, mean_abs: 9.274381622175687, mean: 0.088378877678548379}
  - {name: com_to_feet_center.vertical, mean_abs: 8.4486997297333986, mean: 2.6811176720219247}
  - {name: hip_yaw.left, mean_abs: 8.3320509139604013, mean: 0.70104928641621278}
gait_events:
  left_touchdown: 46
  left_liftoff: 40
  right_touchdown: 46
  right_liftoff: 45
  touchdown_force: 50
  liftoff_force: 20
  min_samples: 1
seconds: {read: 0.048158164000000003, features: 0.019950852000000002, fit: 5.8269798770000003, attribution: 1.9771660019999999, total: 8.5061372540000004}
