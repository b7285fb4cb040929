policy: config/policies/irl_policy_mlp.yaml
env: config/imitation.yaml
plan: config/robustness/sweep.yaml
episodes_per_level: 10
seed: 30000
commit: 0d70bbd+dirty
command: ./catkin_ws/devel/lib/cassie_irl/eval_robustness config/policies/irl_policy_mlp.yaml --out results/robustness/irl --threads 1
machine: 2 cores, 23 GiB, AMD EPYC
threads: 1
wall_seconds: 701.23323578600002
sweeps:
  - name: mass
    parameter: mass_scale
    unit: x
    levels:
      - {level: 0.69999999999999996, falls: 10, episodes: 10, mean_length: 44.600000000000001, mean_step_r_i: 0.61184103337054985, speed: 0.98788847748930642, lateral_drift: 0.18047803146353397}
      - {level: 0.84999999999999998, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.66634034689217969, speed: 0.7490913547532263, lateral_drift: 0.47195435525824092}
      - {level: 1, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70539184936239407, speed: 0.75469019578928576, lateral_drift: 0.12384265632556697}
      - {level: 1.1499999999999999, falls: 10, episodes: 10, mean_length: 75.799999999999997, mean_step_r_i: 0.63297923523752808, speed: 1.0862875483786059, lateral_drift: 0.11624606014323242}
      - {level: 1.3, falls: 10, episodes: 10, mean_length: 43.200000000000003, mean_step_r_i: 0.60029503732111766, speed: 0.98914648545941419, lateral_drift: 0.047199087475833928}
    envelope: [0.84999999999999998, 1]
  - name: payload
    parameter: payload_mass
    unit: kg
    with: payload_z 0.1 m
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70539184936239407, speed: 0.75469019578928576, lateral_drift: 0.12384265632556697}
      - {level: 2.5, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.65591636960017596, speed: 0.82495704793341462, lateral_drift: 0.43752998786448893}
      - {level: 5, falls: 10, episodes: 10, mean_length: 72, mean_step_r_i: 0.6160867906771792, speed: 1.1003359138173452, lateral_drift: 0.16688900459089226}
      - {level: 7.5, falls: 10, episodes: 10, mean_length: 51.200000000000003, mean_step_r_i: 0.60242016304175594, speed: 1.0144471739296539, lateral_drift: 0.12046303376899052}
      - {level: 10, falls: 10, episodes: 10, mean_length: 44.200000000000003, mean_step_r_i: 0.58058292999571304, speed: 0.99685620382620521, lateral_drift: 0.079051230172598297}
    envelope: [0, 2.5]
  - name: friction
    parameter: friction
    unit: ""
    levels:
      - {level: 0.29999999999999999, falls: 7, episodes: 10, mean_length: 213.19999999999999, mean_step_r_i: 0.61238505639522633, speed: 0.68181788313902159, lateral_drift: 0.36844185682705888}
      - {level: 0.5, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.67263029364032956, speed: 0.72241824593089599, lateral_drift: 0.18503977027702587}
      - {level: 0.80000000000000004, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.6986451705087624, speed: 0.74398321113060517, lateral_drift: 0.072396529534711374}
      - {level: 1, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70539184936239407, speed: 0.75469019578928576, lateral_drift: 0.12384265632556697}
      - {level: 1.2, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70816690827689255, speed: 0.75636579815118044, lateral_drift: 0.080696640756432209}
    envelope: [0.5, 1.2]
  - name: motor_strength
    parameter: motor_strength
    unit: x
    levels:
      - {level: 0.69999999999999996, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70572278801553456, speed: 0.7551431099001229, lateral_drift: 0.12245525512715305}
      - {level: 0.80000000000000004, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70519109422818727, speed: 0.75464263698636336, lateral_drift: 0.11916857740134863}
      - {level: 0.84999999999999998, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70548849002287839, speed: 0.75460545583059502, lateral_drift: 0.12106217257980847}
      - {level: 0.90000000000000002, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70490671121354387, speed: 0.75410254943255117, lateral_drift: 0.10782830644705921}
      - {level: 1, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70539184936239407, speed: 0.75469019578928576, lateral_drift: 0.12384265632556697}
    envelope: [0.69999999999999996, 1]
  - name: motor_delay
    parameter: motor_delay
    unit: ms
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70359435504877732, speed: 0.75502456336598456, lateral_drift: 0.089864333027325924}
      - {level: 3, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70539184936239407, speed: 0.75469019578928576, lateral_drift: 0.12384265632556697}
      - {level: 5, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.66706759632927304, speed: 0.72938861125790166, lateral_drift: 0.086585897919155802}
      - {level: 7.5, falls: 8, episodes: 10, mean_length: 205.40000000000001, mean_step_r_i: 0.66397416288525302, speed: 0.98026172372495357, lateral_drift: 0.17188097776959649}
      - {level: 10, falls: 10, episodes: 10, mean_length: 50.899999999999999, mean_step_r_i: 0.63686441962939622, speed: 1.0231330799043956, lateral_drift: 0.1089544153005801}
      - {level: 15, falls: 10, episodes: 10, mean_length: 52.5, mean_step_r_i: 0.60428660462170536, speed: 0.98384797449225503, lateral_drift: 0.25265576774072096}
    envelope: [0, 5]
  - name: observation_delay
    parameter: observation_delay
    unit: ms
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70539184936239407, speed: 0.75469019578928576, lateral_drift: 0.12384265632556697}
      - {level: 5, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.71407777504674352, speed: 0.7574933710413253, lateral_drift: 0.051931032211600267}
      - {level: 10, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.74647882779207764, speed: 0.78689438259128086, lateral_drift: 0.059200198220296665}
      - {level: 15, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7273805378473267, speed: 0.79866551066901681, lateral_drift: 0.11463097794966204}
      - {level: 20, falls: 2, episodes: 10, mean_length: 359.19999999999999, mean_step_r_i: 0.66206983852743928, speed: 0.77881625448005187, lateral_drift: 0.17239707967597168}
    envelope: [0, 15]
  - name: pd_gains
    parameter: pd_gain_scale
    unit: x
    levels:
      - {level: 0.69999999999999996, falls: 2, episodes: 10, mean_length: 330.19999999999999, mean_step_r_i: 0.64896892985380905, speed: 0.82849256010475525, lateral_drift: 0.089087679229414032}
      - {level: 0.84999999999999998, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.69737340806712544, speed: 0.75452027466085403, lateral_drift: 0.026206455696017362}
      - {level: 1, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70539184936239407, speed: 0.75469019578928576, lateral_drift: 0.12384265632556697}
      - {level: 1.1499999999999999, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70492852086962132, speed: 0.75123231946998348, lateral_drift: 0.11546281781258558}
      - {level: 1.3, falls: 2, episodes: 10, mean_length: 368, mean_step_r_i: 0.67055011157471101, speed: 0.75250848333732845, lateral_drift: 0.30633471208433594}
    envelope: [0.84999999999999998, 1.1499999999999999]
  - name: springs
    parameter: spring_stiffness
    unit: x
    levels:
      - {level: 0.5, falls: 10, episodes: 10, mean_length: 67, mean_step_r_i: 0.6223278897866289, speed: 1.1371530984718192, lateral_drift: 0.093153507043141431}
      - {level: 0.75, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.69364186119243476, speed: 0.80370044314494282, lateral_drift: 0.26987060283442216}
      - {level: 1, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70539184936239407, speed: 0.75469019578928576, lateral_drift: 0.12384265632556697}
      - {level: 1.25, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.68030835674142354, speed: 0.71602681793467537, lateral_drift: 0.048587952866428682}
      - {level: 1.5, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.67944395903120069, speed: 0.713839005132614, lateral_drift: 0.15922850825810841}
    envelope: [0.75, 1.5]
  - name: encoder_noise
    parameter: encoder_noise
    unit: rad
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70539184936239407, speed: 0.75469019578928576, lateral_drift: 0.12384265632556697}
      - {level: 0.002, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70486955227063586, speed: 0.75276117754920802, lateral_drift: 0.1041423921454943}
      - {level: 0.0050000000000000001, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70458785334725982, speed: 0.75194282429025383, lateral_drift: 0.083948457194836748}
      - {level: 0.01, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70420776463284773, speed: 0.75276879237734318, lateral_drift: 0.058432038037825484}
      - {level: 0.02, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70301650242036784, speed: 0.75358211826874721, lateral_drift: 0.052298154532290066}
    envelope: [0, 0.02]
  - name: encoder_velocity_noise
    parameter: encoder_velocity_noise
    unit: rad/s
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70539184936239407, speed: 0.75469019578928576, lateral_drift: 0.12384265632556697}
      - {level: 0.050000000000000003, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7026809797068565, speed: 0.75117248387370827, lateral_drift: 0.076765303311501193}
      - {level: 0.10000000000000001, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70167552738897032, speed: 0.75064015786913851, lateral_drift: 0.066801649007068337}
      - {level: 0.20000000000000001, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.69956970214530023, speed: 0.75224031080545806, lateral_drift: 0.04911105625376791}
      - {level: 0.5, falls: 9, episodes: 10, mean_length: 227.40000000000001, mean_step_r_i: 0.65996093829402991, speed: 0.93177723314845551, lateral_drift: 0.19375312964044825}
    envelope: [0, 0.20000000000000001]
  - name: encoder_bias
    parameter: encoder_bias
    unit: rad
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70539184936239407, speed: 0.75469019578928576, lateral_drift: 0.12384265632556697}
      - {level: 0.0050000000000000001, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70491835120206658, speed: 0.75687651154339108, lateral_drift: 0.14147897938286635}
      - {level: 0.01, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.69646946425175871, speed: 0.75961261119792367, lateral_drift: 0.25967763825745183}
      - {level: 0.02, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.6680663847612569, speed: 0.7684238231157271, lateral_drift: 0.51794466766177816}
      - {level: 0.040000000000000001, falls: 3, episodes: 10, mean_length: 319.80000000000001, mean_step_r_i: 0.60911348799217024, speed: 0.82453602857299857, lateral_drift: 0.77657322102764736}
    envelope: [0, 0.02]
  - name: imu_noise
    parameter: imu_noise
    unit: rad
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70539184936239407, speed: 0.75469019578928576, lateral_drift: 0.12384265632556697}
      - {level: 0.0050000000000000001, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70584575799361104, speed: 0.75420702951492635, lateral_drift: 0.074840251202944172}
      - {level: 0.01, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70460403539041161, speed: 0.75452738016972531, lateral_drift: 0.04167199519976076}
      - {level: 0.02, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70445785210198864, speed: 0.76031593017671883, lateral_drift: 0.079959053579383682}
      - {level: 0.040000000000000001, falls: 2, episodes: 10, mean_length: 396, mean_step_r_i: 0.67731955309008351, speed: 0.81283433170927777, lateral_drift: 0.30090782673759831}
    envelope: [0, 0.02]
  - name: imu_bias
    parameter: imu_bias
    unit: rad
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70539184936239407, speed: 0.75469019578928576, lateral_drift: 0.12384265632556697}
      - {level: 0.01, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70767603257869971, speed: 0.76112031668869329, lateral_drift: 0.22901611700213551}
      - {level: 0.02, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.68592229346878519, speed: 0.7702491343285427, lateral_drift: 0.4692278822589836}
      - {level: 0.050000000000000003, falls: 5, episodes: 10, mean_length: 280, mean_step_r_i: 0.61141956376647388, speed: 0.84025654550946738, lateral_drift: 0.71106713055163184}
      - {level: 0.10000000000000001, falls: 9, episodes: 10, mean_length: 105.7, mean_step_r_i: 0.60481998728569919, speed: 1.0084877976165754, lateral_drift: 0.66137999839116268}
    envelope: [0, 0.02]
  - name: gyro_noise
    parameter: gyro_noise
    unit: rad/s
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70539184936239407, speed: 0.75469019578928576, lateral_drift: 0.12384265632556697}
      - {level: 0.02, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70481288487350091, speed: 0.75368374749578559, lateral_drift: 0.10171134038676051}
      - {level: 0.050000000000000003, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70313251553609746, speed: 0.75203622988386076, lateral_drift: 0.070482496413581466}
      - {level: 0.10000000000000001, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7027410964031211, speed: 0.7515793271862341, lateral_drift: 0.053171937361134722}
      - {level: 0.20000000000000001, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.69776155463044576, speed: 0.74943204979788169, lateral_drift: 0.03548424584897171}
    envelope: [0, 0.20000000000000001]
  - name: velocity_noise
    parameter: velocity_noise
    unit: m/s
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70539184936239407, speed: 0.75469019578928576, lateral_drift: 0.12384265632556697}
      - {level: 0.050000000000000003, falls: 1, episodes: 10, mean_length: 394.39999999999998, mean_step_r_i: 0.69898693155221869, speed: 0.775950301088981, lateral_drift: 0.1121571750884989}
      - {level: 0.10000000000000001, falls: 10, episodes: 10, mean_length: 120.5, mean_step_r_i: 0.64501284476707554, speed: 0.98659048291075813, lateral_drift: 0.46213448609133484}
      - {level: 0.20000000000000001, falls: 10, episodes: 10, mean_length: 63.899999999999999, mean_step_r_i: 0.64977804563855102, speed: 1.0566710438332225, lateral_drift: 0.44108445037600985}
      - {level: 0.40000000000000002, falls: 10, episodes: 10, mean_length: 41.600000000000001, mean_step_r_i: 0.65943725874888914, speed: 1.076750785050081, lateral_drift: 0.32999382624462281}
    envelope: [0, 0]
  - name: velocity_bias
    parameter: velocity_bias
    unit: m/s
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70539184936239407, speed: 0.75469019578928576, lateral_drift: 0.12384265632556697}
      - {level: 0.050000000000000003, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.66258297766791041, speed: 0.77448447215283334, lateral_drift: 0.55710655088735517}
      - {level: 0.10000000000000001, falls: 4, episodes: 10, mean_length: 315.69999999999999, mean_step_r_i: 0.59838992610554675, speed: 0.84755239845168062, lateral_drift: 0.71924424278343402}
      - {level: 0.20000000000000001, falls: 9, episodes: 10, mean_length: 101.2, mean_step_r_i: 0.5877934206528973, speed: 0.93676404788766587, lateral_drift: 0.55428668543963144}
      - {level: 0.29999999999999999, falls: 10, episodes: 10, mean_length: 48.799999999999997, mean_step_r_i: 0.59438274362394261, speed: 0.98207213661554127, lateral_drift: 0.51353949874610516}
    envelope: [0, 0.050000000000000003]
  - name: push_left
    parameter: push_impulse
    unit: N s
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70539184936239407, speed: 0.75469019578928576, lateral_drift: 0.12384265632556697}
      - {level: 3, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70437966607250613, speed: 0.75398844597690329, lateral_drift: 0.081256135346004815}
      - {level: 6, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70169219893185475, speed: 0.75336389627628209, lateral_drift: 0.054161651331144943}
      - {level: 9, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70455813434516323, speed: 0.75463865997722857, lateral_drift: 0.036943823873085958}
      - {level: 12, falls: 7, episodes: 10, mean_length: 207.69999999999999, mean_step_r_i: 0.69235238676637523, speed: 0.81346863305891526, lateral_drift: 0.40341828618507403}
    envelope: [0, 9]
  - name: push_left_mid
    parameter: push_impulse
    unit: N s
    with: push_phase 0.5 of the gait cycle
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70539184936239407, speed: 0.75469019578928576, lateral_drift: 0.12384265632556697}
      - {level: 3, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70830349983944352, speed: 0.7569052817995805, lateral_drift: 0.071154426855324346}
      - {level: 6, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70062379990801937, speed: 0.75919371083913023, lateral_drift: 0.041947161993512963}
      - {level: 9, falls: 2, episodes: 10, mean_length: 350.89999999999998, mean_step_r_i: 0.6510907980810503, speed: 0.72299437722078119, lateral_drift: 0.33206820874982312}
      - {level: 12, falls: 10, episodes: 10, mean_length: 120.90000000000001, mean_step_r_i: 0.68232251327623072, speed: 0.59355834723241907, lateral_drift: 0.88869999267630606}
    envelope: [0, 6]
  - name: push_forward
    parameter: push_impulse
    unit: N s
    with: push_direction 0 deg
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70539184936239407, speed: 0.75469019578928576, lateral_drift: 0.12384265632556697}
      - {level: 3, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.71265438331711128, speed: 0.7587422689531792, lateral_drift: 0.11853444795067762}
      - {level: 6, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.71571731533301508, speed: 0.7611721667769511, lateral_drift: 0.11875104959561596}
      - {level: 9, falls: 2, episodes: 10, mean_length: 351.60000000000002, mean_step_r_i: 0.69704534416094666, speed: 0.82882434286454054, lateral_drift: 0.23914258198838398}
      - {level: 12, falls: 10, episodes: 10, mean_length: 123.2, mean_step_r_i: 0.68055134044348098, speed: 1.0573105805520044, lateral_drift: 0.22939804843410613}
    envelope: [0, 6]
  - name: push_backward
    parameter: push_impulse
    unit: N s
    with: push_direction 180 deg
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70539184936239407, speed: 0.75469019578928576, lateral_drift: 0.12384265632556697}
      - {level: 3, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70024114925788505, speed: 0.75159534124733607, lateral_drift: 0.12677902854263295}
      - {level: 6, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.68989507122267946, speed: 0.74598790146394511, lateral_drift: 0.089792383334424547}
      - {level: 9, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.67743332389189226, speed: 0.74010201197998549, lateral_drift: 0.062326602160838976}
      - {level: 12, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.66520999507258194, speed: 0.73428732344369496, lateral_drift: 0.069966545842856526}
    envelope: [0, 12]
  - name: gravel
    terrain: gravel
    unit: m (height cap)
    levels:
      - {level: 0.02, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70911490641835095, speed: 0.76131433504172819, lateral_drift: 0.077685316356487066}
      - {level: 0.040000000000000001, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70012959945096975, speed: 0.7593483475440479, lateral_drift: 0.12944006469229102}
      - {level: 0.059999999999999998, falls: 5, episodes: 10, mean_length: 320.89999999999998, mean_step_r_i: 0.68771460163983933, speed: 0.80971546735189981, lateral_drift: 0.18177045084483598}
      - {level: 0.080000000000000002, falls: 8, episodes: 10, mean_length: 256.30000000000001, mean_step_r_i: 0.68109227234515912, speed: 0.84739583174935385, lateral_drift: 0.10476921743589092}
      - {level: 0.10000000000000001, falls: 10, episodes: 10, mean_length: 212.69999999999999, mean_step_r_i: 0.68438088678559683, speed: 0.83615001263413835, lateral_drift: 0.17482743410735349}
    envelope: [0.02, 0.040000000000000001]
aim:
  - {sweep: mass, lo: 0.84999999999999998, hi: 1.1499999999999999, falls: 10, met: false}
  - {sweep: payload, lo: 0, hi: 5, falls: 10, met: false}
  - {sweep: friction, lo: 0.5, hi: 1.2, falls: 0, met: true}
  - {sweep: motor_strength, lo: 0.84999999999999998, hi: 1, falls: 0, met: true}
  - {sweep: motor_delay, lo: 0, hi: 10, falls: 18, met: false}
  - {sweep: observation_delay, lo: 0, hi: 10, falls: 0, met: true}
  - {sweep: push_left, lo: 0, hi: 3, falls: 0, met: true}
  - {sweep: push_left_mid, lo: 0, hi: 3, falls: 0, met: true}
  - {sweep: push_forward, lo: 0, hi: 3, falls: 0, met: true}
  - {sweep: push_backward, lo: 0, hi: 3, falls: 0, met: true}
aim_met: false
