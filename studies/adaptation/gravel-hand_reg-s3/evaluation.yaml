policy: /work/main/studies/adaptation/gravel-hand_reg-s3/policy_mlp.yaml
env: /work/main/studies/adaptation/gravel-hand_reg-s3/env.yaml
terrain: gravel
reward: 1*r_h + 1*r_v(paper)
episodes: 10
episode_steps: 600
first_map: 0
seed: 30000
flight_force: 10
commit: 8d1438b+dirty
summary:
  falls: 4
  length: {mean: 499, ci95: 113.63608018934831, n: 10}
  mean_speed: {mean: 0.54625489245705183, ci95: 0.10580503062668262, n: 10}
  mean_speed_walking: {mean: 0.6759942620431536, ci95: 0.06421692803227054, n: 10}
  travel: {mean: 9.8363286598021631, ci95: 1.9106593318430545, n: 10}
  drift_final: {mean: 0.91641098316736314, ci95: 0.1811795257776464, n: 10}
  drift_max: {mean: 0.96185319124473057, ci95: 0.19859779125806265, n: 10}
  lateral_velocity_std: {mean: 0.16295153564255682, ci95: 0.032165061273256301, n: 10}
  flight_fraction: {mean: 0.011924950822665868, ci95: 0.0090251630085075793, n: 10}
  return: {mean: 1357.6510837360511, ci95: 316.4345324311368, n: 10}
per_episode:
  - {map_index: 0, map: 9223372036854775808, phase: 14, length: 600, fell: false, mean_speed: 0.61919776444532304, mean_speed_walking: 0.61919776444532304, travel: 11.157649073356632, drift_final: 1.3755882963967663, drift_max: 1.4175796788866506, lateral_velocity_std: 0.16295753518125589, flight_fraction: 0.0050000000000000001, return: 1605.4792221495511, r_imitation: 0.4737049812327021, r_hand: 0.074987607286763583, r_theta: .nan, r_regulariser: 2.6008110962958222}
  - {map_index: 1, map: 9223372036854775809, phase: 3, length: 243, fell: true, mean_speed: 0.36016818907473036, mean_speed_walking: 0.88930417055488986, travel: 6.4589856012581928, drift_final: 0.50872903127720837, drift_max: 0.50872903127720837, lateral_velocity_std: 0.13670439408299143, flight_fraction: 0.012345679012345678, return: 659.34355826785293, r_imitation: 0.59721206993530229, r_hand: 0.12590512510461854, r_theta: .nan, r_regulariser: 2.5874428513063021}
  - {map_index: 2, map: 9223372036854775810, phase: 0, length: 600, fell: false, mean_speed: 0.61450711757661447, mean_speed_walking: 0.61450711757661447, travel: 11.066431892996041, drift_final: 0.84863800603696204, drift_max: 0.88496853645197904, lateral_velocity_std: 0.15322511033226816, flight_fraction: 0.0083333333333333332, return: 1622.3043681006995, r_imitation: 0.48430586329725495, r_hand: 0.097753889375792047, r_theta: .nan, r_regulariser: 2.606086724125376}
  - {map_index: 3, map: 9223372036854775811, phase: 11, length: 457, fell: true, mean_speed: 0.56118882225009192, mean_speed_walking: 0.73679057625832634, travel: 10.094054221085869, drift_final: 0.82470732800179714, drift_max: 0.82470732800179714, lateral_velocity_std: 0.14576430757168546, flight_fraction: 0.017505470459518599, return: 1259.0606621661477, r_imitation: 0.53717517787985147, r_hand: 0.126227836372163, r_theta: .nan, r_regulariser: 2.6288283171642712}
  - {map_index: 4, map: 9223372036854775812, phase: 6, length: 505, fell: true, mean_speed: 0.48239032984529312, mean_speed_walking: 0.57313702555876411, travel: 8.7272836578029889, drift_final: 0.96462953671811313, drift_max: 1.2176412936225187, lateral_velocity_std: 0.17736493544622234, flight_fraction: 0.01782178217821782, return: 1331.6627952495296, r_imitation: 0.48891777240283391, r_hand: 0.07165584011229674, r_theta: .nan, r_regulariser: 2.5653001900847912}
  - {map_index: 5, map: 9223372036854775813, phase: 6, length: 600, fell: false, mean_speed: 0.65017512157571777, mean_speed_walking: 0.65017512157571777, travel: 11.711348722357892, drift_final: 1.0730014339788752, drift_max: 1.1051706591423718, lateral_velocity_std: 0.14990471041075712, flight_fraction: 0.0083333333333333332, return: 1646.7203149823167, r_imitation: 0.50199307640942181, r_hand: 0.1021823030879281, r_theta: .nan, r_regulariser: 2.6423515552159333}
  - {map_index: 6, map: 9223372036854775814, phase: 0, length: 600, fell: false, mean_speed: 0.66904875352874271, mean_speed_walking: 0.66904875352874271, travel: 12.04615045296822, drift_final: 0.61316769227741141, drift_max: 0.63119581663938507, lateral_velocity_std: 0.13626661934563147, flight_fraction: 0, return: 1664.7919546363316, r_imitation: 0.5101516950068864, r_hand: 0.11753085375901942, r_theta: .nan, r_regulariser: 2.6571224039682009}
  - {map_index: 7, map: 9223372036854775815, phase: 12, length: 600, fell: false, mean_speed: 0.64919461101292475, mean_speed_walking: 0.64919461101292475, travel: 11.694037632746772, drift_final: 0.95795428490128842, drift_max: 1.0308453463401861, lateral_velocity_std: 0.13655256466982876, flight_fraction: 0, return: 1668.6096888486568, r_imitation: 0.50780371943599523, r_hand: 0.12355274631153139, r_theta: .nan, r_regulariser: 2.6574634017695642}
  - {map_index: 8, map: 9223372036854775816, phase: 23, length: 600, fell: false, mean_speed: 0.63293553101543443, mean_speed_walking: 0.63293553101543443, travel: 11.398581255996604, drift_final: 1.1619848988704626, drift_max: 1.1619848988704626, lateral_velocity_std: 0.14526930103864619, flight_fraction: 0.0066666666666666671, return: 1641.9877805382973, r_imitation: 0.48978579878716211, r_hand: 0.10538632993090742, r_theta: .nan, r_regulariser: 2.6312599709662545}
  - {map_index: 9, map: 9223372036854775817, phase: 10, length: 185, fell: true, mean_speed: 0.22374268424564633, mean_speed_walking: 0.72565194890479889, travel: 4.0087640874524206, drift_final: 0.83570932321474745, drift_max: 0.83570932321474745, lateral_velocity_std: 0.28550587834628166, flight_fraction: 0.043243243243243246, return: 476.55049242112949, r_imitation: 0.57468550627269688, r_hand: 0.08706368528912023, r_theta: .nan, r_regulariser: 2.4888849223926606}
