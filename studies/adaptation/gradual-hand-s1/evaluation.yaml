policy: /work/main/studies/adaptation/gradual-hand-s1/policy_mlp.yaml
env: /work/main/studies/adaptation/gradual-hand-s1/env.yaml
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
  length: {mean: 346.5, ci95: 191.19401772283564, n: 10}
  mean_speed: {mean: 0.42351435668927728, ci95: 0.22773845895262723, n: 10}
  mean_speed_walking: {mean: 0.75487166763342006, ci95: 0.026853505966741881, n: 10}
  travel: {mean: 7.6221745626757382, ci95: 4.105764931070226, n: 10}
  drift_final: {mean: 0.036569738552196585, ci95: 0.018999831248103973, n: 10}
  drift_max: {mean: 0.078545792164452788, ci95: 0.027119656074686204, n: 10}
  lateral_velocity_std: {mean: 0.093430776607410948, ci95: 0.0059466877379792714, n: 10}
  flight_fraction: {mean: 0.033503626659190093, ci95: 0.026115214712355794, n: 10}
  return: {mean: 142.03479907126584, ci95: 79.95574522953396, n: 10}
per_episode:
  - {map_index: 0, map: 9223372036854775808, phase: 14, length: 104, fell: true, mean_speed: 0.14150578812490855, mean_speed_walking: 0.81637954687447234, travel: 2.5328388893344691, drift_final: 0.02271552536852205, drift_max: 0.045060908880591014, lateral_velocity_std: 0.090726812626731268, flight_fraction: 0.04807692307692308, return: 40.572155576418062, r_imitation: 0.70675462907476738, r_hand: 0.39011688054248139, r_theta: .nan, r_regulariser: 2.4780663200081392}
  - {map_index: 1, map: 9223372036854775809, phase: 3, length: 85, fell: true, mean_speed: 0.11528880819684903, mean_speed_walking: 0.81380335197775788, travel: 2.0708822469538659, drift_final: 0.014041592982926121, drift_max: 0.062096932751139929, lateral_velocity_std: 0.083035398461278234, flight_fraction: 0.082352941176470587, return: 31.214380645085964, r_imitation: 0.735655337015793, r_hand: 0.36722800758924662, r_theta: .nan, r_regulariser: 2.5404699825962251}
  - {map_index: 2, map: 9223372036854775810, phase: 0, length: 91, fell: true, mean_speed: 0.11269352383538082, mean_speed_walking: 0.743034223090423, travel: 2.0196071034965382, drift_final: 0.027101864595525132, drift_max: 0.031525662184621231, lateral_velocity_std: 0.078580181289707798, flight_fraction: 0.065934065934065936, return: 36.740856677370068, r_imitation: 0.72679730119724606, r_hand: 0.40374567777329745, r_theta: .nan, r_regulariser: 2.5523263429585819}
  - {map_index: 3, map: 9223372036854775811, phase: 11, length: 83, fell: true, mean_speed: 0.10719549449374204, mean_speed_walking: 0.77490718911138823, travel: 1.918684809629488, drift_final: 0.015970936323341477, drift_max: 0.050703317261189866, lateral_velocity_std: 0.099068428252889099, flight_fraction: 0.060240963855421686, return: 31.814305683140699, r_imitation: 0.7183732044277118, r_hand: 0.3833048877486831, r_theta: .nan, r_regulariser: 2.4949582013749705}
  - {map_index: 4, map: 9223372036854775812, phase: 6, length: 600, fell: false, mean_speed: 0.72844648229599229, mean_speed_walking: 0.72844648229599229, travel: 13.125731110940283, drift_final: 0.082088993701266294, drift_max: 0.11781461224098494, lateral_velocity_std: 0.099966178907731087, flight_fraction: 0, return: 249.73847495146097, r_imitation: 0.64142618588263856, r_hand: 0.41623079158576831, r_theta: .nan, r_regulariser: 2.7545179865034854}
  - {map_index: 5, map: 9223372036854775813, phase: 6, length: 600, fell: false, mean_speed: 0.71882547272308794, mean_speed_walking: 0.71882547272308794, travel: 12.950730566282296, drift_final: 0.010948210778683368, drift_max: 0.1117081588923792, lateral_velocity_std: 0.10007840884310128, flight_fraction: 0, return: 246.95401685175673, r_imitation: 0.65275830502045695, r_hand: 0.41159002808626122, r_theta: .nan, r_regulariser: 2.749314025480154}
  - {map_index: 6, map: 9223372036854775814, phase: 0, length: 102, fell: true, mean_speed: 0.13152109664639225, mean_speed_walking: 0.77365350968466029, travel: 2.357021192194857, drift_final: 0.033504623309771657, drift_max: 0.033504623309771657, lateral_velocity_std: 0.085429482813457872, flight_fraction: 0.078431372549019607, return: 39.879853359571548, r_imitation: 0.71946149232091816, r_hand: 0.39097895450560344, r_theta: .nan, r_regulariser: 2.5442333097543108}
  - {map_index: 7, map: 9223372036854775815, phase: 12, length: 600, fell: false, mean_speed: 0.71865173617705935, mean_speed_walking: 0.71865173617705935, travel: 12.942868497164847, drift_final: 0.075021402123151379, drift_max: 0.10532613409493007, lateral_velocity_std: 0.098495338389620754, flight_fraction: 0, return: 250.15419338869046, r_imitation: 0.63214812542119636, r_hand: 0.41692365564781741, r_theta: .nan, r_regulariser: 2.742920331674672}
  - {map_index: 8, map: 9223372036854775816, phase: 23, length: 600, fell: false, mean_speed: 0.73480308727644106, mean_speed_walking: 0.73480308727644106, travel: 13.229399912036699, drift_final: 0.021444292950524763, drift_max: 0.095458047623468031, lateral_velocity_std: 0.097889116637170856, flight_fraction: 0, return: 249.8073087061253, r_imitation: 0.62831898995121249, r_hand: 0.41634551451020885, r_theta: .nan, r_regulariser: 2.7478053972988872}
  - {map_index: 9, map: 9223372036854775817, phase: 10, length: 600, fell: false, mean_speed: 0.7262120771229188, mean_speed_walking: 0.7262120771229188, travel: 13.073981298724044, drift_final: 0.062859943388253653, drift_max: 0.13225952440545202, lateral_velocity_std: 0.10103841985242129, flight_fraction: 0, return: 243.47244487303843, r_imitation: 0.61561398867483264, r_hand: 0.4057874081217307, r_theta: .nan, r_regulariser: 2.7362401006966546}
