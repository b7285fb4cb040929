policy: config/policies/irl_policy_mlp.yaml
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
  length: {mean: 349, ci95: 189.38042550168697, n: 10}
  mean_speed: {mean: 0.44160944503449384, ci95: 0.2347738182020859, n: 10}
  mean_speed_walking: {mean: 0.77137071872033969, ci95: 0.056974564826368916, n: 10}
  travel: {mean: 7.9473465980531159, ci95: 4.2303091434898574, n: 10}
  drift_final: {mean: 0.062545198043724673, ci95: 0.030497708608691956, n: 10}
  drift_max: {mean: 0.086118033266448693, ci95: 0.028118787650079431, n: 10}
  lateral_velocity_std: {mean: 0.11039905453267332, ci95: 0.011077796411653176, n: 10}
  flight_fraction: {mean: 0.033184444401213049, ci95: 0.025501682219436113, n: 10}
  return: {mean: 38.765947921030843, ci95: 21.166243792813525, n: 10}
per_episode:
  - {map_index: 0, map: 9223372036854775808, phase: 14, length: 86, fell: true, mean_speed: 0.10475838925617705, mean_speed_walking: 0.73087248318263054, travel: 1.8819043083902347, drift_final: 0.045484705204208026, drift_max: 0.051985586465696981, lateral_velocity_std: 0.10331358361275418, flight_fraction: 0.069767441860465115, return: 9.0072854492127803, r_imitation: 0.67557091620801013, r_hand: 0.10473587731642768, r_theta: .nan, r_regulariser: 2.5139846010132749}
  - {map_index: 1, map: 9223372036854775809, phase: 3, length: 122, fell: true, mean_speed: 0.20169268591202924, mean_speed_walking: 0.9919312421903077, travel: 3.6063396144434634, drift_final: 0.12881960596880065, drift_max: 0.12881960596880065, lateral_velocity_std: 0.15185927495169943, flight_fraction: 0.049180327868852458, return: 14.81412783630989, r_imitation: 0.66132733569974, r_hand: 0.12142727734680238, r_theta: .nan, r_regulariser: 2.4597810725012645}
  - {map_index: 2, map: 9223372036854775810, phase: 0, length: 90, fell: true, mean_speed: 0.11189275683981499, mean_speed_walking: 0.74595171226543333, travel: 2.0125875011175056, drift_final: 0.033432028970453151, drift_max: 0.037140392470891147, lateral_velocity_std: 0.095872069359283024, flight_fraction: 0.066666666666666666, return: 9.5608238578247544, r_imitation: 0.68559691233865638, r_hand: 0.10623137619805283, r_theta: .nan, r_regulariser: 2.5427318067943285}
  - {map_index: 3, map: 9223372036854775811, phase: 11, length: 91, fell: true, mean_speed: 0.10727818726710024, mean_speed_walking: 0.70732870725560604, travel: 1.9262260404424978, drift_final: 0.043421890925455273, drift_max: 0.045322817168266638, lateral_velocity_std: 0.1058155611750754, flight_fraction: 0.076923076923076927, return: 9.3033554324676064, r_imitation: 0.67236405466397242, r_hand: 0.1022346750820616, r_theta: .nan, r_regulariser: 2.5414505848456428}
  - {map_index: 4, map: 9223372036854775812, phase: 6, length: 600, fell: false, mean_speed: 0.75697288271206675, mean_speed_walking: 0.75697288271206675, travel: 13.630467633426045, drift_final: 0.11793601598554759, drift_max: 0.13563891898102201, lateral_velocity_std: 0.10718384661896066, flight_fraction: 0, return: 67.660719097673422, r_imitation: 0.67596661733247931, r_hand: 0.11276786516278904, r_theta: .nan, r_regulariser: 2.6805303759161667}
  - {map_index: 5, map: 9223372036854775813, phase: 6, length: 600, fell: false, mean_speed: 0.74373292989174056, mean_speed_walking: 0.74373292989174056, travel: 13.394914908237755, drift_final: 0.10852842157778075, drift_max: 0.12382527463807075, lateral_velocity_std: 0.10758457442605128, flight_fraction: 0, return: 67.081489414663693, r_imitation: 0.67411306170230123, r_hand: 0.11180248235777282, r_theta: .nan, r_regulariser: 2.68879054536484}
  - {map_index: 6, map: 9223372036854775814, phase: 0, length: 101, fell: true, mean_speed: 0.13098639626292566, mean_speed_walking: 0.77813700750252868, travel: 2.3522802863427121, drift_final: 0.021149409349746698, drift_max: 0.048001654175970764, lateral_velocity_std: 0.11629271300123956, flight_fraction: 0.069306930693069313, return: 11.11819484488257, r_imitation: 0.68088898179715285, r_hand: 0.11008113707804525, r_theta: .nan, r_regulariser: 2.5141155993692932}
  - {map_index: 7, map: 9223372036854775815, phase: 12, length: 600, fell: false, mean_speed: 0.75558406031687531, mean_speed_walking: 0.75558406031687531, travel: 13.602993915765914, drift_final: 0.075884599574186667, drift_max: 0.10635614414335702, lateral_velocity_std: 0.10369435444858865, flight_fraction: 0, return: 66.52191122499697, r_imitation: 0.66285641471590084, r_hand: 0.11086985204166161, r_theta: .nan, r_regulariser: 2.6829074622149203}
  - {map_index: 8, map: 9223372036854775816, phase: 23, length: 600, fell: false, mean_speed: 0.75435291197236698, mean_speed_walking: 0.75435291197236698, travel: 13.585266345840971, drift_final: 0.0076543207352268335, drift_max: 0.069140956601489445, lateral_velocity_std: 0.10272757799161575, flight_fraction: 0, return: 68.828986057773946, r_imitation: 0.64511315588127116, r_hand: 0.11471497676295658, r_theta: .nan, r_regulariser: 2.6840381730926812}
  - {map_index: 9, map: 9223372036854775817, phase: 10, length: 600, fell: false, mean_speed: 0.74884324991384177, mean_speed_walking: 0.74884324991384177, travel: 13.480485426524067, drift_final: 0.043140982145841042, drift_max: 0.11494898205092144, lateral_velocity_std: 0.10964698974146514, flight_fraction: 0, return: 63.762585994502835, r_imitation: 0.62668014257610449, r_hand: 0.10627097665750472, r_theta: .nan, r_regulariser: 2.6769917608983316}
