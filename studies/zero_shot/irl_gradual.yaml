policy: config/policies/irl_policy_mlp.yaml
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
  length: {mean: 349, ci95: 189.38042550168697, n: 10}
  mean_speed: {mean: 0.44184943379491459, ci95: 0.23495581295278659, n: 10}
  mean_speed_walking: {mean: 0.77160972227360181, ci95: 0.05692690185448665, n: 10}
  travel: {mean: 7.9510772182743974, ci95: 4.2331435679757448, n: 10}
  drift_final: {mean: 0.055411399957918162, ci95: 0.027464338787117775, n: 10}
  drift_max: {mean: 0.07930865200577511, ci95: 0.026310307837604976, n: 10}
  lateral_velocity_std: {mean: 0.1104200579595391, ci95: 0.011071914712081124, n: 10}
  flight_fraction: {mean: 0.033184444401213049, ci95: 0.025501682219436113, n: 10}
  return: {mean: 38.83158629014482, ci95: 21.22270631354905, n: 10}
per_episode:
  - {map_index: 0, map: 9223372036854775808, phase: 14, length: 86, fell: true, mean_speed: 0.10475836032039544, mean_speed_walking: 0.73087228130508453, travel: 1.8819038124743321, drift_final: 0.045484615121410762, drift_max: 0.051985550743457093, lateral_velocity_std: 0.10331357288352425, flight_fraction: 0.069767441860465115, return: 9.0072673486602923, r_imitation: 0.67557095531701339, r_hand: 0.10473566684488712, r_theta: .nan, r_regulariser: 2.5139848583336311}
  - {map_index: 1, map: 9223372036854775809, phase: 3, length: 122, fell: true, mean_speed: 0.20168715878732796, mean_speed_walking: 0.99190405960980954, travel: 3.6062454981299128, drift_final: 0.12881644629398764, drift_max: 0.12881644629398764, lateral_velocity_std: 0.15185453824846548, flight_fraction: 0.049180327868852458, return: 14.808636727436308, r_imitation: 0.66133502743759509, r_hand: 0.12138226825767466, r_theta: .nan, r_regulariser: 2.4597719139481979}
  - {map_index: 2, map: 9223372036854775810, phase: 0, length: 90, fell: true, mean_speed: 0.11189524309093826, mean_speed_walking: 0.74596828727292175, travel: 2.0126352415359157, drift_final: 0.03329024410252731, drift_max: 0.037140447575471559, lateral_velocity_std: 0.095834981746871134, flight_fraction: 0.066666666666666666, return: 9.5621127123190703, r_imitation: 0.6855983606929571, r_hand: 0.10624569680354523, r_theta: .nan, r_regulariser: 2.5427328490752155}
  - {map_index: 3, map: 9223372036854775811, phase: 11, length: 91, fell: true, mean_speed: 0.10727816101952768, mean_speed_walking: 0.707328534194688, travel: 1.9262256132100795, drift_final: 0.043421659461498334, drift_max: 0.045322622192324233, lateral_velocity_std: 0.10581552338476916, flight_fraction: 0.076923076923076927, return: 9.3033398801856997, r_imitation: 0.67236409903158778, r_hand: 0.10223450417786484, r_theta: .nan, r_regulariser: 2.5414508786778192}
  - {map_index: 4, map: 9223372036854775812, phase: 6, length: 600, fell: false, mean_speed: 0.75689971631115849, mean_speed_walking: 0.75689971631115849, travel: 13.629380685864245, drift_final: 0.11243786875324491, drift_max: 0.13163046088113914, lateral_velocity_std: 0.1071954631684424, flight_fraction: 0, return: 67.617412825023578, r_imitation: 0.67601457657463082, r_hand: 0.11269568804170596, r_theta: .nan, r_regulariser: 2.681038835569328}
  - {map_index: 5, map: 9223372036854775813, phase: 6, length: 600, fell: false, mean_speed: 0.74350018365175785, mean_speed_walking: 0.74350018365175785, travel: 13.390086108543306, drift_final: 0.079004150730067779, drift_max: 0.098356784841484801, lateral_velocity_std: 0.10687813127764682, flight_fraction: 0, return: 67.63688405734294, r_imitation: 0.67317537645159575, r_hand: 0.11272814009557157, r_theta: .nan, r_regulariser: 2.6854579701006944}
  - {map_index: 6, map: 9223372036854775814, phase: 0, length: 101, fell: true, mean_speed: 0.13098599841258185, mean_speed_walking: 0.77813464403513966, travel: 2.3522782051592577, drift_final: 0.021151514969657434, drift_max: 0.048005578583486086, lateral_velocity_std: 0.11629817689472288, flight_fraction: 0.069306930693069313, return: 11.11770462695417, r_imitation: 0.68088481431969206, r_hand: 0.1100762834351898, r_theta: .nan, r_regulariser: 2.5141382741599227}
  - {map_index: 7, map: 9223372036854775815, phase: 12, length: 600, fell: false, mean_speed: 0.7554898242119954, mean_speed_walking: 0.7554898242119954, travel: 13.600971728780513, drift_final: 0.037513695961527566, drift_max: 0.081610564562972651, lateral_velocity_std: 0.10409955845418227, flight_fraction: 0, return: 66.661854913378491, r_imitation: 0.66339093333942978, r_hand: 0.11110309152229748, r_theta: .nan, r_regulariser: 2.6828617280597777}
  - {map_index: 8, map: 9223372036854775816, phase: 23, length: 600, fell: false, mean_speed: 0.75631675887281369, mean_speed_walking: 0.75631675887281369, travel: 13.619201249438097, drift_final: 0.017197505161726901, drift_max: 0.054348077870597838, lateral_velocity_std: 0.10283999543744056, flight_fraction: 0, return: 69.233835392487265, r_imitation: 0.64560020896123915, r_hand: 0.11538972565414544, r_theta: .nan, r_regulariser: 2.6825970063684612}
  - {map_index: 9, map: 9223372036854775817, phase: 10, length: 600, fell: false, mean_speed: 0.74968293327064894, mean_speed_walking: 0.74968293327064894, travel: 13.491844039608322, drift_final: 0.035796299023532964, drift_max: 0.11586998651282998, lateral_velocity_std: 0.11007063809932598, flight_fraction: 0, return: 63.366814417660429, r_imitation: 0.62544218345091518, r_hand: 0.10561135736276737, r_theta: .nan, r_regulariser: 2.6762370822932815}
