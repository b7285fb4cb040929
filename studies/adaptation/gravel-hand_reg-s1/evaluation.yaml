policy: /work/main/studies/adaptation/gravel-hand_reg-s1/policy_mlp.yaml
env: /work/main/studies/adaptation/gravel-hand_reg-s1/env.yaml
terrain: gravel
reward: 1*r_h + 1*r_v(paper)
episodes: 10
episode_steps: 600
first_map: 0
seed: 30000
flight_force: 10
commit: 8d1438b+dirty
summary:
  falls: 6
  length: {mean: 421.30000000000001, ci95: 132.82991395751182, n: 10}
  mean_speed: {mean: 0.52055481763535161, ci95: 0.14891097738788317, n: 10}
  mean_speed_walking: {mean: 0.75838019012052738, ci95: 0.043189891481497315, n: 10}
  travel: {mean: 9.3609948534732119, ci95: 2.6861955216987559, n: 10}
  drift_final: {mean: 0.46288070402877218, ci95: 0.15683944303317554, n: 10}
  drift_max: {mean: 0.49177161882854364, ci95: 0.1369766140702669, n: 10}
  lateral_velocity_std: {mean: 0.16243739758779438, ci95: 0.036914988269307128, n: 10}
  flight_fraction: {mean: 0.013104561510847972, ci95: 0.0085872155882939713, n: 10}
  return: {mean: 1173.1594149972086, ci95: 381.38612726673972, n: 10}
per_episode:
  - {map_index: 0, map: 9223372036854775808, phase: 14, length: 176, fell: true, mean_speed: 0.24887831313336017, mean_speed_walking: 0.84844879477281876, travel: 4.4601762500206164, drift_final: 0.26151773388263072, drift_max: 0.2971309912065751, lateral_velocity_std: 0.13796821725850178, flight_fraction: 0.034090909090909088, return: 460.9476748255467, r_imitation: 0.63754943121532692, r_hand: 0.10051931569041007, r_theta: .nan, r_regulariser: 2.5185015640001982}
  - {map_index: 1, map: 9223372036854775809, phase: 3, length: 249, fell: true, mean_speed: 0.33123606545893142, mean_speed_walking: 0.79815919387694323, travel: 5.9472557085203777, drift_final: 0.19496214989045035, drift_max: 0.41406578196354915, lateral_velocity_std: 0.3016562227803975, flight_fraction: 0.024096385542168676, return: 684.84187149661921, r_imitation: 0.65160773954607998, r_hand: 0.1419038405647205, r_theta: .nan, r_regulariser: 2.6084651212690906}
  - {map_index: 2, map: 9223372036854775810, phase: 0, length: 600, fell: false, mean_speed: 0.71839732115798571, mean_speed_walking: 0.71839732115798571, travel: 12.934992500242389, drift_final: 0.24671655821993202, drift_max: 0.27777135061179525, lateral_velocity_std: 0.14201942752769536, flight_fraction: 0.0050000000000000001, return: 1641.2680685848015, r_imitation: 0.6002417296700443, r_hand: 0.10358604580708268, r_theta: .nan, r_regulariser: 2.6318607351675825}
  - {map_index: 3, map: 9223372036854775811, phase: 11, length: 261, fell: true, mean_speed: 0.36004565735510929, mean_speed_walking: 0.82769116633358453, travel: 6.4568182821514224, drift_final: 0.43524324056787855, drift_max: 0.43524324056787855, lateral_velocity_std: 0.13555442934993822, flight_fraction: 0.02681992337164751, return: 720.94327498435837, r_imitation: 0.64418559779309226, r_hand: 0.1581120598761121, r_theta: .nan, r_regulariser: 2.6041227101789017}
  - {map_index: 4, map: 9223372036854775812, phase: 6, length: 277, fell: true, mean_speed: 0.31685577988389046, mean_speed_walking: 0.68633020913478082, travel: 5.6980613646184066, drift_final: 0.4062620189269997, drift_max: 0.4062620189269997, lateral_velocity_std: 0.17832923803970965, flight_fraction: 0.018050541516245487, return: 742.57432763566226, r_imitation: 0.62136674423381166, r_hand: 0.11101522511689624, r_theta: .nan, r_regulariser: 2.5697585208602258}
  - {map_index: 5, map: 9223372036854775813, phase: 6, length: 273, fell: true, mean_speed: 0.37232178718369952, mean_speed_walking: 0.81828964216197697, travel: 6.6794898495535522, drift_final: 0.32235540043459726, drift_max: 0.32235540043459726, lateral_velocity_std: 0.15164257014911661, flight_fraction: 0.01098901098901099, return: 761.58168342040847, r_imitation: 0.65976167893988968, r_hand: 0.16908259424221045, r_theta: .nan, r_regulariser: 2.6205939018032458}
  - {map_index: 6, map: 9223372036854775814, phase: 0, length: 600, fell: false, mean_speed: 0.70104691190776458, mean_speed_walking: 0.70104691190776458, travel: 12.626524281206777, drift_final: 0.56112286508629161, drift_max: 0.56426033129510089, lateral_velocity_std: 0.12953424120631379, flight_fraction: 0.0016666666666666668, return: 1732.0245993457461, r_imitation: 0.59089482136707605, r_hand: 0.17242820378966225, r_theta: .nan, r_regulariser: 2.7142794617865817}
  - {map_index: 7, map: 9223372036854775815, phase: 12, length: 600, fell: false, mean_speed: 0.74513493277818132, mean_speed_walking: 0.74513493277818132, travel: 13.405157941580612, drift_final: 0.79150447442066985, drift_max: 0.79150447442066985, lateral_velocity_std: 0.15755175220384532, flight_fraction: 0.0016666666666666668, return: 1670.0883191576029, r_imitation: 0.58353412617505507, r_hand: 0.11802553256880273, r_theta: .nan, r_regulariser: 2.6654549993605388}
  - {map_index: 8, map: 9223372036854775816, phase: 23, length: 600, fell: false, mean_speed: 0.69233012247310477, mean_speed_walking: 0.69233012247310477, travel: 12.469267664751294, drift_final: 0.61668143895834693, drift_max: 0.61668143895834693, lateral_velocity_std: 0.12543863612455128, flight_fraction: 0, return: 1701.6207979696246, r_imitation: 0.59709265121822563, r_hand: 0.15400953165100237, r_theta: .nan, r_regulariser: 2.6820251316317054}
  - {map_index: 9, map: 9223372036854775817, phase: 10, length: 577, fell: true, mean_speed: 0.71930128502148916, mean_speed_walking: 0.74797360660813428, travel: 12.932204692086657, drift_final: 0.79244115989992459, drift_max: 0.79244115989992459, lateral_velocity_std: 0.16467924123787431, flight_fraction: 0.0086655112651646445, return: 1615.7035325517154, r_imitation: 0.58357770618652305, r_hand: 0.14594459502967033, r_theta: .nan, r_regulariser: 2.6542348374689699}
