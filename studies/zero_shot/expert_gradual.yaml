policy: config/policies/expert_mlp.yaml
env: config/adaptation/base.yaml
terrain: gradual
reward: 1*r_h
episodes: 10
episode_steps: 600
first_map: 0
seed: 30000
flight_force: 10
commit: 42dce0b+dirty
summary:
  falls: 5
  length: {mean: 344.5, ci95: 192.66942687463415, n: 10}
  mean_speed: {mean: 0.42215432115207091, ci95: 0.23397938691526005, n: 10}
  mean_speed_walking: {mean: 0.7438070629010709, ci95: 0.019568775539047619, n: 10}
  travel: {mean: 7.5978323313552893, ci95: 4.2163714505045871, n: 10}
  drift_final: {mean: 0.1208646067294236, ci95: 0.041696040681479016, n: 10}
  drift_max: {mean: 0.14626312106705064, ci95: 0.057258294969460034, n: 10}
  lateral_velocity_std: {mean: 0.12238639309391772, ci95: 0.0083953624209828354, n: 10}
  flight_fraction: {mean: 0.028277586813455415, ci95: 0.02374098390831731, n: 10}
  return: {mean: 58.090308391294435, ci95: 36.151185353594869, n: 10}
per_episode:
  - {map_index: 0, map: 9223372036854775808, phase: 14, length: 600, fell: false, mean_speed: 0.7212139094670279, mean_speed_walking: 0.7212139094670279, travel: 12.982089784036658, drift_final: 0.13052424509437882, drift_max: 0.18184471005104869, lateral_velocity_std: 0.13557194806631842, flight_fraction: 0, return: 96.103113961634833, r_imitation: 0.62216715731203931, r_hand: 0.16017185660272473, r_theta: .nan, r_regulariser: 2.7137511179654128}
  - {map_index: 1, map: 9223372036854775809, phase: 3, length: 82, fell: true, mean_speed: 0.10727706926674148, mean_speed_walking: 0.78495416536640106, travel: 1.9212294725262478, drift_final: 0.05583461398325696, drift_max: 0.05583461398325696, lateral_velocity_std: 0.099910501539225066, flight_fraction: 0.036585365853658534, return: 7.7485243982928624, r_imitation: 0.71247322856906559, r_hand: 0.094494199979181251, r_theta: .nan, r_regulariser: 2.524152860537054}
  - {map_index: 2, map: 9223372036854775810, phase: 0, length: 92, fell: true, mean_speed: 0.10731262671553879, mean_speed_walking: 0.69986495684047034, travel: 1.9298871522487842, drift_final: 0.098443378594182424, drift_max: 0.098443378594182424, lateral_velocity_std: 0.12442846160036085, flight_fraction: 0.065217391304347824, return: 12.689807999654992, r_imitation: 0.71076241074349855, r_hand: 0.13793269564842384, r_theta: .nan, r_regulariser: 2.5474051199855854}
  - {map_index: 3, map: 9223372036854775811, phase: 11, length: 86, fell: true, mean_speed: 0.10618511884501772, mean_speed_walking: 0.74082641054663523, travel: 1.901578693649933, drift_final: 0.049362195694633355, drift_max: 0.049362195694633355, lateral_velocity_std: 0.11275771203346154, flight_fraction: 0.081395348837209308, return: 11.63886786032201, r_imitation: 0.70408776679479501, r_hand: 0.13533567279444197, r_theta: .nan, r_regulariser: 2.4929842951109751}
  - {map_index: 4, map: 9223372036854775812, phase: 6, length: 600, fell: false, mean_speed: 0.74013133496723149, mean_speed_walking: 0.74013133496723149, travel: 13.333064952518601, drift_final: 0.14411054341760177, drift_max: 0.16153292872358421, lateral_velocity_std: 0.12860997344139419, flight_fraction: 0, return: 108.50145170699965, r_imitation: 0.67652523250322194, r_hand: 0.18083575284499942, r_theta: .nan, r_regulariser: 2.7414877081027011}
  - {map_index: 5, map: 9223372036854775813, phase: 6, length: 87, fell: true, mean_speed: 0.11331600774207738, mean_speed_walking: 0.78148970856605093, travel: 2.0358834178919318, drift_final: 0.10268129665736778, drift_max: 0.10268129665736778, lateral_velocity_std: 0.12339556073167283, flight_fraction: 0.068965517241379309, return: 6.8414096229133428, r_imitation: 0.70266466085608659, r_hand: 0.078636892217394741, r_theta: .nan, r_regulariser: 2.4844053230059253}
  - {map_index: 6, map: 9223372036854775814, phase: 0, length: 98, fell: true, mean_speed: 0.12562018700498451, mean_speed_walking: 0.76910318574480308, travel: 2.250076956360139, drift_final: 0.092445415681481402, drift_max: 0.092445415681481402, lateral_velocity_std: 0.10772292431959007, flight_fraction: 0.030612244897959183, return: 12.719826098941187, r_imitation: 0.71159311635782763, r_hand: 0.12979414386674681, r_theta: .nan, r_regulariser: 2.5454844782164474}
  - {map_index: 7, map: 9223372036854775815, phase: 12, length: 600, fell: false, mean_speed: 0.73155216088405728, mean_speed_walking: 0.73155216088405728, travel: 13.174135995898457, drift_final: 0.22747307725072555, drift_max: 0.2573617805514879, lateral_velocity_std: 0.12952183485861171, flight_fraction: 0, return: 107.18791021930129, r_imitation: 0.65794103543970717, r_hand: 0.1786465170321688, r_theta: .nan, r_regulariser: 2.7389690851793631}
  - {map_index: 8, map: 9223372036854775816, phase: 23, length: 600, fell: false, mean_speed: 0.74432573519921463, mean_speed_walking: 0.74432573519921463, travel: 13.401402420874835, drift_final: 0.10183591425651048, drift_max: 0.18347778899558947, lateral_velocity_std: 0.12865691512264649, flight_fraction: 0, return: 112.1328190105688, r_imitation: 0.6549553886072399, r_hand: 0.18688803168428134, r_theta: .nan, r_regulariser: 2.7427323647892696}
  - {map_index: 9, map: 9223372036854775817, phase: 10, length: 600, fell: false, mean_speed: 0.72460906142881798, mean_speed_walking: 0.72460906142881798, travel: 13.048974467547314, drift_final: 0.20593538666409769, drift_max: 0.27964710173787422, lateral_velocity_std: 0.13328809922589599, flight_fraction: 0, return: 105.33935303431547, r_imitation: 0.61825490130563332, r_hand: 0.17556558839052577, r_theta: .nan, r_regulariser: 2.7284492683937827}
