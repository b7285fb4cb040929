policy: /work/main/studies/adaptation/gradual-hand-s2/policy_mlp.yaml
env: /work/main/studies/adaptation/gradual-hand-s2/env.yaml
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
  length: {mean: 347.60000000000002, ci95: 190.37901269793372, n: 10}
  mean_speed: {mean: 0.45621650705349726, ci95: 0.23920701700375957, n: 10}
  mean_speed_walking: {mean: 0.82291698927542056, ci95: 0.054273198723517525, n: 10}
  travel: {mean: 8.2056896596121387, ci95: 4.3121667449542205, n: 10}
  drift_final: {mean: 0.17616373960606141, ci95: 0.12670764215896438, n: 10}
  drift_max: {mean: 0.2038197050683995, ci95: 0.12612855063209399, n: 10}
  lateral_velocity_std: {mean: 0.14042748861016144, ci95: 0.0341727827912938, n: 10}
  flight_fraction: {mean: 0.030423053333506915, ci95: 0.023736891671646127, n: 10}
  return: {mean: 125.41466012637272, ci95: 69.286033974390023, n: 10}
per_episode:
  - {map_index: 0, map: 9223372036854775808, phase: 14, length: 113, fell: true, mean_speed: 0.19114344778841474, mean_speed_walking: 1.014920961708397, travel: 3.4148805515485483, drift_final: 0.38782150735424703, drift_max: 0.38782150735424703, lateral_velocity_std: 0.21543254924461375, flight_fraction: 0.070796460176991149, return: 40.98793659174946, r_imitation: 0.6297766599921788, r_hand: 0.36272510258185364, r_theta: .nan, r_regulariser: 2.4004591265194608}
  - {map_index: 1, map: 9223372036854775809, phase: 3, length: 85, fell: true, mean_speed: 0.11957305856885389, mean_speed_walking: 0.84404511930955683, travel: 2.1415087696128965, drift_final: 0.035518987795854016, drift_max: 0.053360849959909827, lateral_velocity_std: 0.10517888288943673, flight_fraction: 0.070588235294117646, return: 29.692730273207069, r_imitation: 0.69060496211294042, r_hand: 0.34932623850831845, r_theta: .nan, r_regulariser: 2.515749621524106}
  - {map_index: 2, map: 9223372036854775810, phase: 0, length: 89, fell: true, mean_speed: 0.12180137640614269, mean_speed_walking: 0.82113287464815299, travel: 2.1820264473546849, drift_final: 0.016305061531863948, drift_max: 0.033724243409553475, lateral_velocity_std: 0.095209746321974015, flight_fraction: 0.06741573033707865, return: 32.637648259978349, r_imitation: 0.67775763778143527, r_hand: 0.36671514898852076, r_theta: .nan, r_regulariser: 2.5291304300465529}
  - {map_index: 3, map: 9223372036854775811, phase: 11, length: 96, fell: true, mean_speed: 0.13782013739514329, mean_speed_walking: 0.8613758587196455, travel: 2.4634996069827855, drift_final: 0.37505995707727197, drift_max: 0.37505995707727197, lateral_velocity_std: 0.22739386639185719, flight_fraction: 0.041666666666666664, return: 34.40434218727183, r_imitation: 0.66393659858318954, r_hand: 0.35837856445074823, r_theta: .nan, r_regulariser: 2.4351830914178971}
  - {map_index: 4, map: 9223372036854775812, phase: 6, length: 600, fell: false, mean_speed: 0.76545484568638689, mean_speed_walking: 0.76545484568638689, travel: 13.783990496216111, drift_final: 0.13608268020727385, drift_max: 0.20974757224531163, lateral_velocity_std: 0.13309195038973104, flight_fraction: 0, return: 217.50776898271135, r_imitation: 0.64863712885344071, r_hand: 0.36251294830451891, r_theta: .nan, r_regulariser: 2.6843777758011638}
  - {map_index: 5, map: 9223372036854775813, phase: 6, length: 600, fell: false, mean_speed: 0.7673252426190319, mean_speed_walking: 0.7673252426190319, travel: 13.814353196497386, drift_final: 0.23430364981857557, drift_max: 0.26909481682283704, lateral_velocity_std: 0.13946254242493009, flight_fraction: 0, return: 211.5821690328479, r_imitation: 0.64163699055086099, r_hand: 0.35263694838807985, r_theta: .nan, r_regulariser: 2.6789597625311417}
  - {map_index: 6, map: 9223372036854775814, phase: 0, length: 93, fell: true, mean_speed: 0.12764443117013657, mean_speed_walking: 0.82351245916217153, travel: 2.2866616825452399, drift_final: 0.068719293805393544, drift_max: 0.068719293805393544, lateral_velocity_std: 0.098324601718907098, flight_fraction: 0.053763440860215055, return: 32.993072133484816, r_imitation: 0.6712162753230857, r_hand: 0.35476421648908402, r_theta: .nan, r_regulariser: 2.5335588537416167}
  - {map_index: 7, map: 9223372036854775815, phase: 12, length: 600, fell: false, mean_speed: 0.77752598355856317, mean_speed_walking: 0.77752598355856317, travel: 13.998874812867131, drift_final: 0.00010370729738478854, drift_max: 0.066380556048856482, lateral_velocity_std: 0.11360980811724393, flight_fraction: 0, return: 230.90352325939762, r_imitation: 0.68988141315213469, r_hand: 0.38483920543232936, r_theta: .nan, r_regulariser: 2.7110506343445837}
  - {map_index: 8, map: 9223372036854775816, phase: 23, length: 600, fell: false, mean_speed: 0.78990789870793177, mean_speed_walking: 0.78990789870793177, travel: 14.218324783236559, drift_final: 0.038104011052184292, drift_max: 0.052890313640047495, lateral_velocity_std: 0.11081682023637361, flight_fraction: 0, return: 231.55146478081483, r_imitation: 0.70864638777851396, r_hand: 0.3859191079680247, r_theta: .nan, r_regulariser: 2.7152276442795769}
  - {map_index: 9, map: 9223372036854775817, phase: 10, length: 600, fell: false, mean_speed: 0.76396864863436742, mean_speed_walking: 0.76396864863436742, travel: 13.75277624926005, drift_final: 0.46961854012056525, drift_max: 0.52139794032056652, lateral_velocity_std: 0.16575411836654708, flight_fraction: 0, return: 191.88594576226402, r_imitation: 0.60304249097167928, r_hand: 0.31980990960377337, r_theta: .nan, r_regulariser: 2.6389508433705204}
