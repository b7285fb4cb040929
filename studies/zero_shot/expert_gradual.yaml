policy: config/policies/expert_mlp.yaml
env: config/adaptation/base.yaml
terrain: gradual
reward: 1*r_h
episodes: 10
episode_steps: 600
first_map: 0
seed: 30000
flight_force: 10
commit: 8d1438b+dirty
summary:
  falls: 5
  length: {mean: 344.10000000000002, ci95: 192.96227110614134, n: 10}
  mean_speed: {mean: 0.42038176669353133, ci95: 0.23448355896006476, n: 10}
  mean_speed_walking: {mean: 0.73860758864348741, ci95: 0.019068111855884522, n: 10}
  travel: {mean: 7.5665555941679896, ci95: 4.2254526483156578, n: 10}
  drift_final: {mean: 0.11272236593918775, ci95: 0.040192559688611532, n: 10}
  drift_max: {mean: 0.14072914127550012, ci95: 0.055599474154267352, n: 10}
  lateral_velocity_std: {mean: 0.12191802975867236, ci95: 0.0083083162809819925, n: 10}
  flight_fraction: {mean: 0.028407851685361623, ci95: 0.023750093464899879, n: 10}
  return: {mean: 58.209669581015042, ci95: 36.161134576399135, n: 10}
per_episode:
  - {map_index: 0, map: 9223372036854775808, phase: 14, length: 600, fell: false, mean_speed: 0.720275673854603, mean_speed_walking: 0.720275673854603, travel: 12.966996591580722, drift_final: 0.11742062561249433, drift_max: 0.17495587263783582, lateral_velocity_std: 0.13641703107874259, flight_fraction: 0, return: 93.74355174275631, r_imitation: 0.6207330694443749, r_hand: 0.15623925290459384, r_theta: .nan, r_regulariser: 2.7106128477749096}
  - {map_index: 1, map: 9223372036854775809, phase: 3, length: 82, fell: true, mean_speed: 0.10727709880709481, mean_speed_walking: 0.78495438151532781, travel: 1.9212300586311326, drift_final: 0.055833992024415489, drift_max: 0.055833992024415489, lateral_velocity_std: 0.099910009630434574, flight_fraction: 0.036585365853658534, return: 7.7485111964587334, r_imitation: 0.7124734522563857, r_hand: 0.094494038981204065, r_theta: .nan, r_regulariser: 2.5241534993682828}
  - {map_index: 2, map: 9223372036854775810, phase: 0, length: 92, fell: true, mean_speed: 0.10711447228526734, mean_speed_walking: 0.69857264533870012, travel: 1.923460893805562, drift_final: 0.078543352332461319, drift_max: 0.078543352332461319, lateral_velocity_std: 0.11414556567182706, flight_fraction: 0.065217391304347824, return: 12.922230557537478, r_imitation: 0.71194190709391836, r_hand: 0.14045902779932043, r_theta: .nan, r_regulariser: 2.5602791867363242}
  - {map_index: 3, map: 9223372036854775811, phase: 11, length: 86, fell: true, mean_speed: 0.10618509543415752, mean_speed_walking: 0.74082624721505252, travel: 1.901578294706822, drift_final: 0.049362206608755343, drift_max: 0.049362206608755343, lateral_velocity_std: 0.11275772894258945, flight_fraction: 0.081395348837209308, return: 11.638871702947602, r_imitation: 0.70408769621284961, r_hand: 0.1353357174761349, r_theta: .nan, r_regulariser: 2.4929841008566833}
  - {map_index: 4, map: 9223372036854775812, phase: 6, length: 600, fell: false, mean_speed: 0.74034941213322314, mean_speed_walking: 0.74034941213322314, travel: 13.336863837274706, drift_final: 0.13859632445100725, drift_max: 0.15590174490522329, lateral_velocity_std: 0.12769670276438652, flight_fraction: 0, return: 107.18779368844329, r_imitation: 0.67624367377949846, r_hand: 0.17864632281407217, r_theta: .nan, r_regulariser: 2.7438715108187139}
  - {map_index: 5, map: 9223372036854775813, phase: 6, length: 87, fell: true, mean_speed: 0.11331589596693786, mean_speed_walking: 0.78148893770301975, travel: 2.0358815469962437, drift_final: 0.10268177503263778, drift_max: 0.10268177503263778, lateral_velocity_std: 0.1233958723814946, flight_fraction: 0.068965517241379309, return: 6.8413907614958784, r_imitation: 0.7026644224957298, r_hand: 0.07863667541949286, r_theta: .nan, r_regulariser: 2.4844053136365534}
  - {map_index: 6, map: 9223372036854775814, phase: 0, length: 94, fell: true, mean_speed: 0.11337748142443928, mean_speed_walking: 0.72368605164535715, travel: 2.0358240328829607, drift_final: 0.089433272501649813, drift_max: 0.089433272501649813, lateral_velocity_std: 0.1121423089202179, flight_fraction: 0.031914893617021274, return: 13.398400157796097, r_imitation: 0.71042556604835105, r_hand: 0.14253617189144785, r_theta: .nan, r_regulariser: 2.5468978569557041}
  - {map_index: 7, map: 9223372036854775815, phase: 12, length: 600, fell: false, mean_speed: 0.73177923592893768, mean_speed_walking: 0.73177923592893768, travel: 13.180685136848785, drift_final: 0.20890769353337757, drift_max: 0.24400012077035013, lateral_velocity_std: 0.12979862641120826, flight_fraction: 0, return: 110.50393932732349, r_imitation: 0.66009075888688107, r_hand: 0.18417323221220583, r_theta: .nan, r_regulariser: 2.7426275738926504}
  - {map_index: 8, map: 9223372036854775816, phase: 23, length: 600, fell: false, mean_speed: 0.73938978454954896, mean_speed_walking: 0.73938978454954896, travel: 13.313433259119892, drift_final: 0.081784299271287872, drift_max: 0.1866142237819638, lateral_velocity_std: 0.13152219640697455, flight_fraction: 0, return: 112.29216087970937, r_imitation: 0.65541010170351399, r_hand: 0.18715360146618229, r_theta: .nan, r_regulariser: 2.738839106560059}
  - {map_index: 9, map: 9223372036854775817, phase: 10, length: 600, fell: false, mean_speed: 0.72475351655110309, mean_speed_walking: 0.72475351655110309, travel: 13.049602289833068, drift_final: 0.20466011802379069, drift_max: 0.26996485215970861, lateral_velocity_std: 0.13139425537884813, flight_fraction: 0, return: 105.81984579568221, r_imitation: 0.6175662637012278, r_hand: 0.17636640965947034, r_theta: .nan, r_regulariser: 2.7254341702336871}
