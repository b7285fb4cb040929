policy: /work/main/results/pipeline/small/adaptation/work/gravel-hand-s1/policy_mlp.yaml
env: /work/main/results/pipeline/small/adaptation/work/gravel-hand-s1/env.yaml
terrain: gravel
reward: 1*r_h
episodes: 10
episode_steps: 600
first_map: 0
seed: 30000
flight_force: 10
commit: 915548b
summary:
  falls: 10
  length: {mean: 98.099999999999994, ci95: 12.3409785365667, n: 10}
  mean_speed: {mean: 0.10819648383524508, ci95: 0.038741051438597303, n: 10}
  mean_speed_walking: {mean: 0.67233221707129642, ci95: 0.2504130879763824, n: 10}
  travel: {mean: 1.9530180439117046, ci95: 0.6815505541568595, n: 10}
  drift_final: {mean: 0.60734477789394425, ci95: 0.17135354661156971, n: 10}
  drift_max: {mean: 0.60734477789394425, ci95: 0.17135354661156971, n: 10}
  lateral_velocity_std: {mean: 0.43192395966570507, ci95: 0.069046313082081756, n: 10}
  flight_fraction: {mean: 0.048312569324550775, ci95: 0.014975803052442817, n: 10}
  return: {mean: 38.133346389782922, ci95: 6.0212979983437345, n: 10}
per_episode:
  - {map_index: 0, map: 9223372036854775808, phase: 14, length: 95, fell: true, mean_speed: 0.14752888959180752, mean_speed_walking: 0.93176140794825801, travel: 2.6415124663411254, drift_final: 0.65515856581546283, drift_max: 0.65515856581546283, lateral_velocity_std: 0.52648820586290834, flight_fraction: 0.042105263157894736, return: 42.772103653012586, r_imitation: 0.7318929194344147, r_hand: 0.45023267003171141, r_theta: .nan, r_regulariser: 2.4837213841281311}
  - {map_index: 1, map: 9223372036854775809, phase: 3, length: 98, fell: true, mean_speed: 0.15326180483620355, mean_speed_walking: 0.93833758062981765, travel: 2.7471236918062281, drift_final: 0.3114910513783255, drift_max: 0.3114910513783255, lateral_velocity_std: 0.42457846814754197, flight_fraction: 0.071428571428571425, return: 41.490840850644787, r_imitation: 0.71259363487020755, r_hand: 0.42337592704739579, r_theta: .nan, r_regulariser: 2.4396224693569359}
  - {map_index: 2, map: 9223372036854775810, phase: 0, length: 117, fell: true, mean_speed: 0.079093365297062401, mean_speed_walking: 0.4056070015233969, travel: 1.4607834573958047, drift_final: 0.59672876253331719, drift_max: 0.59672876253331719, lateral_velocity_std: 0.24763617240959135, flight_fraction: 0.034188034188034191, return: 39.799423841850974, r_imitation: 0.67734446520047753, r_hand: 0.34016601574231603, r_theta: .nan, r_regulariser: 2.3671748921016076}
  - {map_index: 3, map: 9223372036854775811, phase: 11, length: 83, fell: true, mean_speed: 0.13495909466438977, mean_speed_walking: 0.97560791323655249, travel: 2.4176849609693551, drift_final: 0.46130382432869493, drift_max: 0.46130382432869493, lateral_velocity_std: 0.42330543186566694, flight_fraction: 0.012048192771084338, return: 35.656229924982583, r_imitation: 0.70474061648313924, r_hand: 0.4295931316262962, r_theta: .nan, r_regulariser: 2.4484413594543932}
  - {map_index: 4, map: 9223372036854775812, phase: 6, length: 89, fell: true, mean_speed: 0.022028092148669062, mean_speed_walking: 0.14850399201349929, travel: 0.431283382897379, drift_final: 1.0256111073384839, drift_max: 1.0256111073384839, lateral_velocity_std: 0.57442615557484111, flight_fraction: 0.056179775280898875, return: 26.350968949827585, r_imitation: 0.64001516612185483, r_hand: 0.2960783028070515, r_theta: .nan, r_regulariser: 2.2144919509409542}
  - {map_index: 5, map: 9223372036854775813, phase: 6, length: 88, fell: true, mean_speed: 0.019375630197528491, mean_speed_walking: 0.13210656952860333, travel: 0.38498213827775318, drift_final: 0.98258578288002263, drift_max: 0.98258578288002263, lateral_velocity_std: 0.5473442728699236, flight_fraction: 0.056818181818181816, return: 25.373177339602545, r_imitation: 0.63368735765962925, r_hand: 0.28833156067730165, r_theta: .nan, r_regulariser: 2.2005108060307177}
  - {map_index: 6, map: 9223372036854775814, phase: 0, length: 123, fell: true, mean_speed: 0.17853481382863035, mean_speed_walking: 0.87090153087136757, travel: 3.1963233537118296, drift_final: 0.44615403751934524, drift_max: 0.44615403751934524, lateral_velocity_std: 0.39355514557756527, flight_fraction: 0.032520325203252036, return: 53.152745209855695, r_imitation: 0.7224473462280957, r_hand: 0.43213613991752597, r_theta: .nan, r_regulariser: 2.4655878080392326}
  - {map_index: 7, map: 9223372036854775815, phase: 12, length: 80, fell: true, mean_speed: 0.12913996182116183, mean_speed_walking: 0.96854971365871378, travel: 2.3118255492345661, drift_final: 0.41742508251084293, drift_max: 0.41742508251084293, lateral_velocity_std: 0.388883554629052, flight_fraction: 0.037499999999999999, return: 34.940386115901354, r_imitation: 0.70157524012713035, r_hand: 0.43675482644876695, r_theta: .nan, r_regulariser: 2.4567578431268435}
  - {map_index: 8, map: 9223372036854775816, phase: 23, length: 125, fell: true, mean_speed: 0.092333111567807005, mean_speed_walking: 0.44319893552547363, travel: 1.6880336553795914, drift_final: 0.7040299106960668, drift_max: 0.7040299106960668, lateral_velocity_std: 0.42261351240123918, flight_fraction: 0.056000000000000001, return: 45.552244616119353, r_imitation: 0.68486039455019276, r_hand: 0.36441795692895484, r_theta: .nan, r_regulariser: 2.3444468096843889}
  - {map_index: 9, map: 9223372036854775817, phase: 10, length: 83, fell: true, mean_speed: 0.1257100743991906, mean_speed_walking: 0.90874752577728146, travel: 2.25062778310342, drift_final: 0.4729596539388814, drift_max: 0.4729596539388814, lateral_velocity_std: 0.37040867731872068, flight_fraction: 0.084337349397590355, return: 36.245343396031778, r_imitation: 0.69290362982138265, r_hand: 0.4366908842895395, r_theta: .nan, r_regulariser: 2.3712677331132035}
