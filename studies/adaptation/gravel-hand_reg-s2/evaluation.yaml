policy: /work/main/studies/adaptation/gravel-hand_reg-s2/policy_mlp.yaml
env: /work/main/studies/adaptation/gravel-hand_reg-s2/env.yaml
terrain: gravel
reward: 1*r_h + 1*r_v(paper)
episodes: 10
episode_steps: 600
first_map: 0
seed: 30000
flight_force: 10
commit: 8d1438b+dirty
summary:
  falls: 8
  length: {mean: 374.80000000000001, ci95: 104.12234955166926, n: 10}
  mean_speed: {mean: 0.45972455625122766, ci95: 0.12628242935000394, n: 10}
  mean_speed_walking: {mean: 0.74149825747513598, ci95: 0.087371631194921112, n: 10}
  travel: {mean: 8.2685980367484504, ci95: 2.2685765199393115, n: 10}
  drift_final: {mean: 0.54401334866511919, ci95: 0.23078844331226883, n: 10}
  drift_max: {mean: 0.5863370679534361, ci95: 0.20486933245284034, n: 10}
  lateral_velocity_std: {mean: 0.21580737723883442, ci95: 0.0728212909505533, n: 10}
  flight_fraction: {mean: 0.023004141257893095, ci95: 0.011136722948645213, n: 10}
  return: {mean: 1011.464731056888, ci95: 289.83953637180679, n: 10}
per_episode:
  - {map_index: 0, map: 9223372036854775808, phase: 14, length: 600, fell: false, mean_speed: 0.70518740643706379, mean_speed_walking: 0.70518740643706379, travel: 12.692277246469409, drift_final: 0.84767716560784412, drift_max: 0.84767716560784412, lateral_velocity_std: 0.16374836944467078, flight_fraction: 0.01, return: 1556.6945989135877, r_imitation: 0.58175369257293097, r_hand: 0.044814382343027211, r_theta: .nan, r_regulariser: 2.5496766158462849}
  - {map_index: 1, map: 9223372036854775809, phase: 3, length: 276, fell: true, mean_speed: 0.40302699268675518, mean_speed_walking: 0.87614563627555464, travel: 7.2457700326637928, drift_final: 0.51632859741256487, drift_max: 0.51632859741256487, lateral_velocity_std: 0.30865716422050482, flight_fraction: 0.014492753623188406, return: 736.03532589173244, r_imitation: 0.63093746163399012, r_hand: 0.10418827904640257, r_theta: .nan, r_regulariser: 2.5626063799816139}
  - {map_index: 2, map: 9223372036854775810, phase: 0, length: 189, fell: true, mean_speed: 0.25104584401656732, mean_speed_walking: 0.79697093338592806, travel: 4.4982411394662618, drift_final: 0.30917752157920386, drift_max: 0.30917752157920386, lateral_velocity_std: 0.20707382175865605, flight_fraction: 0.042328042328042326, return: 512.1399693257963, r_imitation: 0.63016906176799803, r_hand: 0.13464557252017251, r_theta: .nan, r_regulariser: 2.5750897149179059}
  - {map_index: 3, map: 9223372036854775811, phase: 11, length: 318, fell: true, mean_speed: 0.38805755922726104, mean_speed_walking: 0.7321840740137, travel: 6.9968968067189001, drift_final: 0.64013980670764847, drift_max: 0.64013980670764847, lateral_velocity_std: 0.42963060351955989, flight_fraction: 0.0220125786163522, return: 818.77235142407494, r_imitation: 0.60013586955984677, r_hand: 0.070741815051586651, r_theta: .nan, r_regulariser: 2.5040140070366976}
  - {map_index: 4, map: 9223372036854775812, phase: 6, length: 478, fell: true, mean_speed: 0.62185589121376528, mean_speed_walking: 0.78057224838547945, travel: 11.169906314237721, drift_final: 0.45497443729877041, drift_max: 0.62734408522974217, lateral_velocity_std: 0.14163177683824971, flight_fraction: 0.010460251046025104, return: 1300.5704446796165, r_imitation: 0.58784438824582608, r_hand: 0.10594326666093537, r_theta: .nan, r_regulariser: 2.6149154042169247}
  - {map_index: 5, map: 9223372036854775813, phase: 6, length: 259, fell: true, mean_speed: 0.36068992400022037, mean_speed_walking: 0.83557511351402414, travel: 6.4719137419542356, drift_final: 0.01327765403777389, drift_max: 0.18035786178979513, lateral_velocity_std: 0.15201214246530032, flight_fraction: 0.030888030888030889, return: 715.46878858388277, r_imitation: 0.65900748124875452, r_hand: 0.14823874232110579, r_theta: .nan, r_regulariser: 2.6141890128290206}
  - {map_index: 6, map: 9223372036854775814, phase: 0, length: 273, fell: true, mean_speed: 0.19754569386327148, mean_speed_walking: 0.43416636013905818, travel: 3.5992182846034999, drift_final: 1.1377597620374174, drift_max: 1.1377597620374174, lateral_velocity_std: 0.31101367012816805, flight_fraction: 0.05128205128205128, return: 702.07934746545652, r_imitation: 0.5797683775475766, r_hand: 0.093587211951016588, r_theta: .nan, r_regulariser: 2.4781320095341743}
  - {map_index: 7, map: 9223372036854775815, phase: 12, length: 600, fell: false, mean_speed: 0.69116439600803115, mean_speed_walking: 0.69116439600803115, travel: 12.446230595022659, drift_final: 0.76995359628136151, drift_max: 0.77967067886695907, lateral_velocity_std: 0.12878258427116784, flight_fraction: 0.0033333333333333335, return: 1697.7885896449116, r_imitation: 0.58075002590661462, r_hand: 0.14277141646838662, r_theta: .nan, r_regulariser: 2.6868762329398037}
  - {map_index: 8, map: 9223372036854775816, phase: 23, length: 317, fell: true, mean_speed: 0.42527808756829527, mean_speed_walking: 0.80494275249519609, travel: 7.6325360460743346, drift_final: 0.25401623536664469, drift_max: 0.32043178158928093, lateral_velocity_std: 0.19776832762843893, flight_fraction: 0.031545741324921134, return: 839.12444246289226, r_imitation: 0.60811890984470396, r_hand: 0.098767110161092145, r_theta: .nan, r_regulariser: 2.5483131499742164}
  - {map_index: 9, map: 9223372036854775817, phase: 10, length: 438, fell: true, mean_speed: 0.55339376749104552, mean_speed_walking: 0.75807365409732264, travel: 9.9329901602736719, drift_final: 0.49682871032196291, drift_max: 0.50448341871390534, lateral_velocity_std: 0.11775531211362812, flight_fraction: 0.013698630136986301, return: 1235.9734521769296, r_imitation: 0.60744061320283083, r_hand: 0.16680425442931504, r_theta: .nan, r_regulariser: 2.655052942321666}
