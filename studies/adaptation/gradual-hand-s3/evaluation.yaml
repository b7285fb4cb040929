policy: /work/main/studies/adaptation/gradual-hand-s3/policy_mlp.yaml
env: /work/main/studies/adaptation/gradual-hand-s3/env.yaml
terrain: gradual
reward: 1*r_h
episodes: 10
episode_steps: 600
first_map: 0
seed: 30000
flight_force: 10
commit: 8d1438b+dirty
summary:
  falls: 7
  length: {mean: 246.19999999999999, ci95: 174.72762023263522, n: 10}
  mean_speed: {mean: 0.28933339885221893, ci95: 0.19140092659037536, n: 10}
  mean_speed_walking: {mean: 0.74975646658531292, ci95: 0.039113907489501373, n: 10}
  travel: {mean: 5.2030763784596576, ci95: 3.4529436409397958, n: 10}
  drift_final: {mean: 0.13096891927521809, ci95: 0.047904249623751206, n: 10}
  drift_max: {mean: 0.16170704566304786, ci95: 0.049078054245393972, n: 10}
  lateral_velocity_std: {mean: 0.13373410360636639, ci95: 0.0088100627787685622, n: 10}
  flight_fraction: {mean: 0.047759912151357456, ci95: 0.024794259035787147, n: 10}
  return: {mean: 99.317070061599267, ci95: 73.455445822216163, n: 10}
per_episode:
  - {map_index: 0, map: 9223372036854775808, phase: 14, length: 88, fell: true, mean_speed: 0.11245239547014549, mean_speed_walking: 0.76672087820553747, travel: 2.0147859201136877, drift_final: 0.082057996489170157, drift_max: 0.10986377796252567, lateral_velocity_std: 0.11490432229214663, flight_fraction: 0.090909090909090912, return: 32.609666150575727, r_imitation: 0.6945141557437805, r_hand: 0.37056438807472419, r_theta: .nan, r_regulariser: 2.5133219120170742}
  - {map_index: 1, map: 9223372036854775809, phase: 3, length: 95, fell: true, mean_speed: 0.12104689869065276, mean_speed_walking: 0.76450672857254376, travel: 2.1663874379828258, drift_final: 0.14020661446017843, drift_max: 0.14020661446017843, lateral_velocity_std: 0.11836953310188514, flight_fraction: 0.063157894736842107, return: 34.272806714415317, r_imitation: 0.71435924355623359, r_hand: 0.36076638646752968, r_theta: .nan, r_regulariser: 2.5599971724691106}
  - {map_index: 2, map: 9223372036854775810, phase: 0, length: 90, fell: true, mean_speed: 0.1117415825876306, mean_speed_walking: 0.7449438839175373, travel: 2.003088218906131, drift_final: 0.10106753787854519, drift_max: 0.10106753787854519, lateral_velocity_std: 0.15621528749662969, flight_fraction: 0.066666666666666666, return: 35.38717141328285, r_imitation: 0.71657724403519707, r_hand: 0.39319079348092056, r_theta: .nan, r_regulariser: 2.58843589608087}
  - {map_index: 3, map: 9223372036854775811, phase: 11, length: 79, fell: true, mean_speed: 0.10251268615281285, mean_speed_walking: 0.77857736318592041, travel: 1.8345355050884031, drift_final: 0.14950933350919751, drift_max: 0.14950933350919751, lateral_velocity_std: 0.1408141429661017, flight_fraction: 0.063291139240506333, return: 30.122870277950881, r_imitation: 0.70310546547639519, r_hand: 0.38130215541709978, r_theta: .nan, r_regulariser: 2.5117384292711078}
  - {map_index: 4, map: 9223372036854775812, phase: 6, length: 600, fell: false, mean_speed: 0.67742991544021203, mean_speed_walking: 0.67742991544021203, travel: 12.20892737273091, drift_final: 0.2650707515102898, drift_max: 0.31649622403281008, lateral_velocity_std: 0.13793289728043448, flight_fraction: 0, return: 247.59068361884388, r_imitation: 0.60932302499711666, r_hand: 0.41265113936473979, r_theta: .nan, r_regulariser: 2.7543314363147191}
  - {map_index: 5, map: 9223372036854775813, phase: 6, length: 104, fell: true, mean_speed: 0.13808526865260998, mean_speed_walking: 0.79664578068813441, travel: 2.4740607176682348, drift_final: 0.14721230988131703, drift_max: 0.14721230988131703, lateral_velocity_std: 0.12271530756471108, flight_fraction: 0.04807692307692308, return: 38.496480404234561, r_imitation: 0.6945596663315583, r_hand: 0.37015846542533232, r_theta: .nan, r_regulariser: 2.4581979891182195}
  - {map_index: 6, map: 9223372036854775814, phase: 0, length: 101, fell: true, mean_speed: 0.13344995518296857, mean_speed_walking: 0.79277201098793215, travel: 2.3884497938812825, drift_final: 0.11777099444448519, drift_max: 0.11777099444448519, lateral_velocity_std: 0.13828806770130866, flight_fraction: 0.069306930693069313, return: 37.497259585887178, r_imitation: 0.70972128372991206, r_hand: 0.37125999589987307, r_theta: .nan, r_regulariser: 2.5501006618969839}
  - {map_index: 7, map: 9223372036854775815, phase: 12, length: 600, fell: false, mean_speed: 0.68039699362132333, mean_speed_walking: 0.68039699362132333, travel: 12.254915137348654, drift_final: 0.20475112447391847, drift_max: 0.25343157471224298, lateral_velocity_std: 0.13588260419374051, flight_fraction: 0, return: 249.77501693112157, r_imitation: 0.6261917655593362, r_hand: 0.41629169488520262, r_theta: .nan, r_regulariser: 2.7588422512206381}
  - {map_index: 8, map: 9223372036854775816, phase: 23, length: 600, fell: false, mean_speed: 0.67211314940349709, mean_speed_walking: 0.67211314940349709, travel: 12.107662165046346, drift_final: 0.050251697203085768, drift_max: 0.14091021442045903, lateral_velocity_std: 0.14076860868316907, flight_fraction: 0, return: 246.83113423474504, r_imitation: 0.60699675468395931, r_hand: 0.41138522372457503, r_theta: .nan, r_regulariser: 2.7484353316212959}
  - {map_index: 9, map: 9223372036854775817, phase: 10, length: 105, fell: true, mean_speed: 0.14410514332033608, mean_speed_walking: 0.8234579618304918, travel: 2.5779515158300987, drift_final: 0.051790832901993565, drift_max: 0.14060187532871751, lateral_velocity_std: 0.13145026478353705, flight_fraction: 0.076190476190476197, return: 40.587611284935669, r_imitation: 0.70360974336912385, r_hand: 0.38654867890414923, r_theta: .nan, r_regulariser: 2.4829934741582287}
