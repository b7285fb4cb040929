policy: /work/main/studies/adaptation/gravel-hand-s2/policy_mlp.yaml
env: /work/main/studies/adaptation/gravel-hand-s2/env.yaml
terrain: gravel
reward: 1*r_h
episodes: 10
episode_steps: 600
first_map: 0
seed: 30000
flight_force: 10
commit: 8d1438b+dirty
summary:
  falls: 9
  length: {mean: 302.60000000000002, ci95: 122.20997983078141, n: 10}
  mean_speed: {mean: 0.36413879450282416, ci95: 0.12660702956891523, n: 10}
  mean_speed_walking: {mean: 0.75157898678494672, ci95: 0.046981863480946483, n: 10}
  travel: {mean: 6.5411768408837574, ci95: 2.2834275219610474, n: 10}
  drift_final: {mean: 0.21393463987629929, ci95: 0.10541271363753064, n: 10}
  drift_max: {mean: 0.2677464006095579, ci95: 0.10137987461882665, n: 10}
  lateral_velocity_std: {mean: 0.15502201983924943, ci95: 0.012208870380629854, n: 10}
  flight_fraction: {mean: 0.022176311279696548, ci95: 0.011004753234297199, n: 10}
  return: {mean: 120.79287246524552, ci95: 44.974901737317936, n: 10}
per_episode:
  - {map_index: 0, map: 9223372036854775808, phase: 14, length: 117, fell: true, mean_speed: 0.16365415153258545, mean_speed_walking: 0.83925205914146395, travel: 2.9309972833749014, drift_final: 0.1498545368950428, drift_max: 0.1498545368950428, lateral_velocity_std: 0.17383360933754863, flight_fraction: 0.05128205128205128, return: 49.55673118988333, r_imitation: 0.69407860148260403, r_hand: 0.42356180504173785, r_theta: .nan, r_regulariser: 2.5330842427866238}
  - {map_index: 1, map: 9223372036854775809, phase: 3, length: 227, fell: true, mean_speed: 0.29415824867580687, mean_speed_walking: 0.7775107894514719, travel: 5.2782513787478642, drift_final: 0.0940099129338616, drift_max: 0.23096076584673148, lateral_velocity_std: 0.15054993692253502, flight_fraction: 0.030837004405286344, return: 93.945619086531039, r_imitation: 0.68430799155950384, r_hand: 0.41385735280410152, r_theta: .nan, r_regulariser: 2.6210137294790332}
  - {map_index: 2, map: 9223372036854775810, phase: 0, length: 371, fell: true, mean_speed: 0.47147270456298579, mean_speed_walking: 0.76248954915846756, travel: 8.4727123874929955, drift_final: 0.38299163597740721, drift_max: 0.38299163597740721, lateral_velocity_std: 0.15118152785294231, flight_fraction: 0.0215633423180593, return: 153.35179616360611, r_imitation: 0.63592104910723524, r_hand: 0.41334715947063644, r_theta: .nan, r_regulariser: 2.6426546282211336}
  - {map_index: 3, map: 9223372036854775811, phase: 11, length: 192, fell: true, mean_speed: 0.2459808664703885, mean_speed_walking: 0.7686902077199641, travel: 4.4038670880177264, drift_final: 0.10290320858104837, drift_max: 0.16546374092507615, lateral_velocity_std: 0.1903710320100179, flight_fraction: 0.015625, return: 82.667628609963117, r_imitation: 0.68550185193095803, r_hand: 0.43056056567689122, r_theta: .nan, r_regulariser: 2.5936434522034109}
  - {map_index: 4, map: 9223372036854775812, phase: 6, length: 167, fell: true, mean_speed: 0.21875340794930129, mean_speed_walking: 0.78594038784180109, travel: 3.9194213014806669, drift_final: 0.079357569300255865, drift_max: 0.18867150591035864, lateral_velocity_std: 0.13900514137029657, flight_fraction: 0.023952095808383235, return: 70.689571160608267, r_imitation: 0.6754756070307445, r_hand: 0.4232908452731034, r_theta: .nan, r_regulariser: 2.5576911403482523}
  - {map_index: 5, map: 9223372036854775813, phase: 6, length: 436, fell: true, mean_speed: 0.51041660052620597, mean_speed_walking: 0.70240816586175125, travel: 9.1734881145887055, drift_final: 0.20853873597188163, drift_max: 0.36980987306519425, lateral_velocity_std: 0.15036095750181361, flight_fraction: 0.0091743119266055051, return: 166.26410038526626, r_imitation: 0.60160571191847179, r_hand: 0.38133967978272076, r_theta: .nan, r_regulariser: 2.6318773549115022}
  - {map_index: 6, map: 9223372036854775814, phase: 0, length: 121, fell: true, mean_speed: 0.1611752855383744, mean_speed_walking: 0.79921629192582355, travel: 2.8848244371157534, drift_final: 0.10440771159525594, drift_max: 0.10440771159525594, lateral_velocity_std: 0.14930436460396082, flight_fraction: 0.041322314049586778, return: 51.78037216363979, r_imitation: 0.71343215328288268, r_hand: 0.42793696003008092, r_theta: .nan, r_regulariser: 2.6017803485799966}
  - {map_index: 7, map: 9223372036854775815, phase: 12, length: 275, fell: true, mean_speed: 0.34434511855702171, mean_speed_walking: 0.75129844048804739, travel: 6.1795050587094238, drift_final: 0.32258721604333268, drift_max: 0.32258721604333268, lateral_velocity_std: 0.16762546764953315, flight_fraction: 0.014545454545454545, return: 110.86846527588089, r_imitation: 0.65543353416329153, r_hand: 0.4031580555486578, r_theta: .nan, r_regulariser: 2.5981811915807831}
  - {map_index: 8, map: 9223372036854775816, phase: 23, length: 520, fell: true, mean_speed: 0.63409069779318561, mean_speed_walking: 0.73164311283829109, travel: 11.402661097572135, drift_final: 0.17629657777394786, drift_max: 0.19478787694338998, lateral_velocity_std: 0.13879271444768371, flight_fraction: 0.013461538461538462, return: 202.03823839060314, r_imitation: 0.60773612913123953, r_hand: 0.38853507382808294, r_theta: .nan, r_regulariser: 2.635146861023598}
  - {map_index: 9, map: 9223372036854775817, phase: 10, length: 600, fell: false, mean_speed: 0.59734086342238579, mean_speed_walking: 0.59734086342238579, travel: 10.766040261737405, drift_final: 0.51839929369095927, drift_max: 0.56792914289378937, lateral_velocity_std: 0.13919544669616235, flight_fraction: 0, return: 226.76620222647335, r_imitation: 0.56219211823354187, r_hand: 0.37794367037745558, r_theta: .nan, r_regulariser: 2.6380579970559701}
