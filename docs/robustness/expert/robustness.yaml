policy: config/policies/expert_mlp.yaml
env: config/imitation.yaml
plan: config/robustness/sweep.yaml
episodes_per_level: 10
seed: 30000
commit: 0d70bbd
command: ./catkin_ws/devel/lib/cassie_irl/eval_robustness config/policies/expert_mlp.yaml --out results/robustness/expert --threads 1
machine: 2 cores, 23 GiB, AMD EPYC
threads: 1
wall_seconds: 981.21959251800001
sweeps:
  - name: mass
    parameter: mass_scale
    unit: x
    levels:
      - {level: 0.69999999999999996, falls: 10, episodes: 10, mean_length: 41.799999999999997, mean_step_r_i: 0.57943711628227246, speed: 1.0587333012271887, lateral_drift: 0.23881236609982975}
      - {level: 0.84999999999999998, falls: 10, episodes: 10, mean_length: 131.19999999999999, mean_step_r_i: 0.60776432533259817, speed: 0.95256650150022304, lateral_drift: 0.78214142813081344}
      - {level: 1, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7142383778418433, speed: 0.73777237161275933, lateral_drift: 0.23068800252465055}
      - {level: 1.1499999999999999, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.66206497219228477, speed: 0.77125798430525427, lateral_drift: 0.10583394614099473}
      - {level: 1.3, falls: 10, episodes: 10, mean_length: 57.100000000000001, mean_step_r_i: 0.616093446330501, speed: 1.106636427027236, lateral_drift: 0.11628058870498852}
    envelope: [1, 1.1499999999999999]
  - name: payload
    parameter: payload_mass
    unit: kg
    with: payload_z 0.1 m
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7142383778418433, speed: 0.73777237161275933, lateral_drift: 0.23068800252465055}
      - {level: 2.5, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.68372463715902776, speed: 0.7435582618350719, lateral_drift: 0.17613539839525311}
      - {level: 5, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.66054771826212011, speed: 0.77161679999330901, lateral_drift: 0.10803319152607756}
      - {level: 7.5, falls: 10, episodes: 10, mean_length: 168.80000000000001, mean_step_r_i: 0.58244613916977717, speed: 0.96362758411461835, lateral_drift: 0.24076796464201303}
      - {level: 10, falls: 10, episodes: 10, mean_length: 50.200000000000003, mean_step_r_i: 0.59932805309003889, speed: 1.0712554877997249, lateral_drift: 0.18540942506354294}
    envelope: [0, 5]
  - name: friction
    parameter: friction
    unit: ""
    levels:
      - {level: 0.29999999999999999, falls: 10, episodes: 10, mean_length: 138.69999999999999, mean_step_r_i: 0.66249731284726121, speed: 0.748959553303706, lateral_drift: 0.18623493701110591}
      - {level: 0.5, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.71854386967594452, speed: 0.74399337570906066, lateral_drift: 0.12551262897152521}
      - {level: 0.80000000000000004, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7148431782413226, speed: 0.73956691895372262, lateral_drift: 0.22437120530505927}
      - {level: 1, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7142383778418433, speed: 0.73777237161275933, lateral_drift: 0.23068800252465055}
      - {level: 1.2, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.71180409878447082, speed: 0.73684983062337051, lateral_drift: 0.23175283916658168}
    envelope: [0.5, 1.2]
  - name: motor_strength
    parameter: motor_strength
    unit: x
    levels:
      - {level: 0.69999999999999996, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.71419223110490426, speed: 0.73782161049898354, lateral_drift: 0.23162951441433238}
      - {level: 0.80000000000000004, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.71508252958264806, speed: 0.73821211689497268, lateral_drift: 0.21971316286203413}
      - {level: 0.84999999999999998, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7143287643587708, speed: 0.73779307211749301, lateral_drift: 0.22828574826497908}
      - {level: 0.90000000000000002, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.71452665842197216, speed: 0.73747026248330372, lateral_drift: 0.22605708560943119}
      - {level: 1, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7142383778418433, speed: 0.73777237161275933, lateral_drift: 0.23068800252465055}
    envelope: [0.69999999999999996, 1]
  - name: motor_delay
    parameter: motor_delay
    unit: ms
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.71321194733487014, speed: 0.74195460875827068, lateral_drift: 0.24250922072382647}
      - {level: 3, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7142383778418433, speed: 0.73777237161275933, lateral_drift: 0.23068800252465055}
      - {level: 5, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.74746247643678276, speed: 0.76864721784214896, lateral_drift: 0.20922140145831075}
      - {level: 7.5, falls: 5, episodes: 10, mean_length: 302.19999999999999, mean_step_r_i: 0.65356322728942839, speed: 0.7548149186063553, lateral_drift: 0.45583488851017789}
      - {level: 10, falls: 10, episodes: 10, mean_length: 112.3, mean_step_r_i: 0.6399755856608359, speed: 0.8142062721496881, lateral_drift: 0.36990431157696946}
      - {level: 15, falls: 10, episodes: 10, mean_length: 55.799999999999997, mean_step_r_i: 0.61402659937349424, speed: 0.94494898308680608, lateral_drift: 0.15028332579036766}
    envelope: [0, 5]
  - name: observation_delay
    parameter: observation_delay
    unit: ms
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7142383778418433, speed: 0.73777237161275933, lateral_drift: 0.23068800252465055}
      - {level: 5, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.73042114605159836, speed: 0.73846053260584399, lateral_drift: 0.079354237425743795}
      - {level: 10, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.73660720001054114, speed: 0.76190096966714971, lateral_drift: 0.16511494724649745}
      - {level: 15, falls: 2, episodes: 10, mean_length: 372.60000000000002, mean_step_r_i: 0.67912267346885291, speed: 0.78493882586412544, lateral_drift: 0.35936238820524746}
      - {level: 20, falls: 5, episodes: 10, mean_length: 271.10000000000002, mean_step_r_i: 0.64738246714158199, speed: 0.68145714000361135, lateral_drift: 0.60420419852201068}
    envelope: [0, 10]
  - name: pd_gains
    parameter: pd_gain_scale
    unit: x
    levels:
      - {level: 0.69999999999999996, falls: 2, episodes: 10, mean_length: 331.19999999999999, mean_step_r_i: 0.6706653429798286, speed: 0.78627340882879093, lateral_drift: 0.21010332434387785}
      - {level: 0.84999999999999998, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.71852222975147539, speed: 0.75781629018396723, lateral_drift: 0.054435219521206904}
      - {level: 1, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7142383778418433, speed: 0.73777237161275933, lateral_drift: 0.23068800252465055}
      - {level: 1.1499999999999999, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.71249408093771405, speed: 0.73102855498198582, lateral_drift: 0.2788220291043641}
      - {level: 1.3, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.71774290680002684, speed: 0.73497495885561004, lateral_drift: 0.30242858539670225}
    envelope: [0.84999999999999998, 1.3]
  - name: springs
    parameter: spring_stiffness
    unit: x
    levels:
      - {level: 0.5, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.67170145240016699, speed: 0.76785838953591923, lateral_drift: 0.12386892081100306}
      - {level: 0.75, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.69543836729869224, speed: 0.7341424695209614, lateral_drift: 0.24763022825238221}
      - {level: 1, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7142383778418433, speed: 0.73777237161275933, lateral_drift: 0.23068800252465055}
      - {level: 1.25, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7250094706343404, speed: 0.7430951085650821, lateral_drift: 0.09640485763569398}
      - {level: 1.5, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.71744493216690031, speed: 0.74178825136751247, lateral_drift: 0.043321248888423855}
    envelope: [0.5, 1.5]
  - name: encoder_noise
    parameter: encoder_noise
    unit: rad
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7142383778418433, speed: 0.73777237161275933, lateral_drift: 0.23068800252465055}
      - {level: 0.002, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7144834702982904, speed: 0.73868989048899247, lateral_drift: 0.22499167136855053}
      - {level: 0.0050000000000000001, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.71329940712168227, speed: 0.73820924471423377, lateral_drift: 0.22222589754122324}
      - {level: 0.01, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.71506452739216475, speed: 0.73958066587659466, lateral_drift: 0.19331020650113359}
      - {level: 0.02, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.71461445078152364, speed: 0.7426933943477726, lateral_drift: 0.11106371440756738}
    envelope: [0, 0.02]
  - name: encoder_velocity_noise
    parameter: encoder_velocity_noise
    unit: rad/s
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7142383778418433, speed: 0.73777237161275933, lateral_drift: 0.23068800252465055}
      - {level: 0.050000000000000003, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.71694584524244398, speed: 0.74033788600327299, lateral_drift: 0.20145684002507105}
      - {level: 0.10000000000000001, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.72153349268802436, speed: 0.74556480991813756, lateral_drift: 0.13351039075042198}
      - {level: 0.20000000000000001, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.73330936623174003, speed: 0.76135240403093485, lateral_drift: 0.042068840413091613}
      - {level: 0.5, falls: 1, episodes: 10, mean_length: 396.5, mean_step_r_i: 0.70640683437244367, speed: 0.75844218329504109, lateral_drift: 0.23912840254664758}
    envelope: [0, 0.20000000000000001]
  - name: encoder_bias
    parameter: encoder_bias
    unit: rad
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7142383778418433, speed: 0.73777237161275933, lateral_drift: 0.23068800252465055}
      - {level: 0.0050000000000000001, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.71883582627746856, speed: 0.74299966526087535, lateral_drift: 0.22430413306564706}
      - {level: 0.01, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.72152016788564899, speed: 0.74561664951089035, lateral_drift: 0.22142756840527497}
      - {level: 0.02, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.71805105165030458, speed: 0.75367138960334201, lateral_drift: 0.19803302321039992}
      - {level: 0.040000000000000001, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.67908963350305451, speed: 0.76684404405175965, lateral_drift: 0.38847953530845603}
    envelope: [0, 0.040000000000000001]
  - name: imu_noise
    parameter: imu_noise
    unit: rad
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7142383778418433, speed: 0.73777237161275933, lateral_drift: 0.23068800252465055}
      - {level: 0.0050000000000000001, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7152575157643164, speed: 0.73924100712014984, lateral_drift: 0.20105413435655692}
      - {level: 0.01, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.71644924000124044, speed: 0.74048263585003538, lateral_drift: 0.16103434115743193}
      - {level: 0.02, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7172477042069294, speed: 0.74176111310377335, lateral_drift: 0.054694025000969496}
      - {level: 0.040000000000000001, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.69385108782004623, speed: 0.73704179179278762, lateral_drift: 0.19957911848186874}
    envelope: [0, 0.040000000000000001]
  - name: imu_bias
    parameter: imu_bias
    unit: rad
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7142383778418433, speed: 0.73777237161275933, lateral_drift: 0.23068800252465055}
      - {level: 0.01, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.72573870861709611, speed: 0.75067058988394941, lateral_drift: 0.18774422869210391}
      - {level: 0.02, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.73040790184264193, speed: 0.7615298220816028, lateral_drift: 0.19183694628177586}
      - {level: 0.050000000000000003, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.65556694800813442, speed: 0.79808376571155004, lateral_drift: 0.42663118488884227}
      - {level: 0.10000000000000001, falls: 2, episodes: 10, mean_length: 371.19999999999999, mean_step_r_i: 0.55190938349381535, speed: 0.78413041681695572, lateral_drift: 1.0447480635218429}
    envelope: [0, 0.050000000000000003]
  - name: gyro_noise
    parameter: gyro_noise
    unit: rad/s
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7142383778418433, speed: 0.73777237161275933, lateral_drift: 0.23068800252465055}
      - {level: 0.02, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.71422795332658295, speed: 0.7384799536241573, lateral_drift: 0.22459404825689569}
      - {level: 0.050000000000000003, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.71587046406949517, speed: 0.73954629816951689, lateral_drift: 0.19963138769394589}
      - {level: 0.10000000000000001, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.71959518550753387, speed: 0.74317717503669412, lateral_drift: 0.15617300999659725}
      - {level: 0.20000000000000001, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.72527524014936251, speed: 0.75002488715657001, lateral_drift: 0.063375722038167992}
    envelope: [0, 0.20000000000000001]
  - name: velocity_noise
    parameter: velocity_noise
    unit: m/s
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7142383778418433, speed: 0.73777237161275933, lateral_drift: 0.23068800252465055}
      - {level: 0.050000000000000003, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70993477856571352, speed: 0.74296234724968835, lateral_drift: 0.12010452272199842}
      - {level: 0.10000000000000001, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.65330140852275986, speed: 0.71420873669126772, lateral_drift: 0.23608084615298597}
      - {level: 0.20000000000000001, falls: 10, episodes: 10, mean_length: 154.80000000000001, mean_step_r_i: 0.62920484931922727, speed: 0.66676347700702487, lateral_drift: 0.5632481061006831}
      - {level: 0.40000000000000002, falls: 10, episodes: 10, mean_length: 56, mean_step_r_i: 0.64453865431477708, speed: 0.81684285928701639, lateral_drift: 0.56711604339703003}
    envelope: [0, 0.10000000000000001]
  - name: velocity_bias
    parameter: velocity_bias
    unit: m/s
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7142383778418433, speed: 0.73777237161275933, lateral_drift: 0.23068800252465055}
      - {level: 0.050000000000000003, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70336125954150852, speed: 0.76593455967112634, lateral_drift: 0.3061185776470261}
      - {level: 0.10000000000000001, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.62056707087657859, speed: 0.79885298857034626, lateral_drift: 0.76580907438166257}
      - {level: 0.20000000000000001, falls: 5, episodes: 10, mean_length: 254.59999999999999, mean_step_r_i: 0.5393265046619734, speed: 0.72453100851024321, lateral_drift: 0.97434707970873657}
      - {level: 0.29999999999999999, falls: 10, episodes: 10, mean_length: 107.8, mean_step_r_i: 0.56431904717494519, speed: 0.83603940442871472, lateral_drift: 0.7354113640695823}
    envelope: [0, 0.10000000000000001]
  - name: push_left
    parameter: push_impulse
    unit: N s
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7142383778418433, speed: 0.73777237161275933, lateral_drift: 0.23068800252465055}
      - {level: 3, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.71700423430034754, speed: 0.74041303993157226, lateral_drift: 0.17651676236830754}
      - {level: 6, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.69420296714056862, speed: 0.73335751812627614, lateral_drift: 0.13863053003599479}
      - {level: 9, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.69312857185404186, speed: 0.73534908881489236, lateral_drift: 0.11067563230205515}
      - {level: 12, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.67730022940649637, speed: 0.72721784867544548, lateral_drift: 0.13522479368908855}
    envelope: [0, 12]
  - name: push_left_mid
    parameter: push_impulse
    unit: N s
    with: push_phase 0.5 of the gait cycle
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7142383778418433, speed: 0.73777237161275933, lateral_drift: 0.23068800252465055}
      - {level: 3, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.71440757970442959, speed: 0.73966374947420588, lateral_drift: 0.17977549200698414}
      - {level: 6, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70856501273193595, speed: 0.73534845550543149, lateral_drift: 0.068064530341492929}
      - {level: 9, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.67607963448412878, speed: 0.72364303546712727, lateral_drift: 0.14797469468322288}
      - {level: 12, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.66414857057283594, speed: 0.72055599204299892, lateral_drift: 0.23806637872745692}
    envelope: [0, 12]
  - name: push_forward
    parameter: push_impulse
    unit: N s
    with: push_direction 0 deg
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7142383778418433, speed: 0.73777237161275933, lateral_drift: 0.23068800252465055}
      - {level: 3, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.71922704184104824, speed: 0.74195251997084222, lateral_drift: 0.22694497712888345}
      - {level: 6, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7214253753475115, speed: 0.74385526985710182, lateral_drift: 0.14946776070492976}
      - {level: 9, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.69600237438446499, speed: 0.73719351947457923, lateral_drift: 0.070454075333192687}
      - {level: 12, falls: 10, episodes: 10, mean_length: 141.5, mean_step_r_i: 0.68001894103225591, speed: 0.54542465221174297, lateral_drift: 0.23563231676431923}
    envelope: [0, 9]
  - name: push_backward
    parameter: push_impulse
    unit: N s
    with: push_direction 180 deg
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7142383778418433, speed: 0.73777237161275933, lateral_drift: 0.23068800252465055}
      - {level: 3, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.71203168759065094, speed: 0.73748001163089938, lateral_drift: 0.2080508218313645}
      - {level: 6, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.71237819227756116, speed: 0.73749511195928241, lateral_drift: 0.17139761390952613}
      - {level: 9, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.6924745452778136, speed: 0.7321247132405484, lateral_drift: 0.1372839434547623}
      - {level: 12, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.67184311339367409, speed: 0.71643867862361699, lateral_drift: 0.1962344024836308}
    envelope: [0, 12]
  - name: gravel
    terrain: gravel
    unit: m (height cap)
    levels:
      - {level: 0.02, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.71920572186250364, speed: 0.7477584009415883, lateral_drift: 0.16870389975701827}
      - {level: 0.040000000000000001, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7106480791175247, speed: 0.74410923203950208, lateral_drift: 0.16874187359696602}
      - {level: 0.059999999999999998, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.69136126771018014, speed: 0.73465555361711965, lateral_drift: 0.12706784394910331}
      - {level: 0.080000000000000002, falls: 3, episodes: 10, mean_length: 359.30000000000001, mean_step_r_i: 0.6684255152207339, speed: 0.7009114848300082, lateral_drift: 0.26202426191596445}
      - {level: 0.10000000000000001, falls: 6, episodes: 10, mean_length: 312.30000000000001, mean_step_r_i: 0.67203696618880704, speed: 0.76630451997542393, lateral_drift: 0.25630005603016115}
    envelope: [0.02, 0.059999999999999998]
aim:
  - {sweep: mass, lo: 0.84999999999999998, hi: 1.1499999999999999, falls: 10, met: false}
  - {sweep: payload, lo: 0, hi: 5, falls: 0, met: true}
  - {sweep: friction, lo: 0.5, hi: 1.2, falls: 0, met: true}
  - {sweep: motor_strength, lo: 0.84999999999999998, hi: 1, falls: 0, met: true}
  - {sweep: motor_delay, lo: 0, hi: 10, falls: 15, met: false}
  - {sweep: observation_delay, lo: 0, hi: 10, falls: 0, met: true}
  - {sweep: push_left, lo: 0, hi: 3, falls: 0, met: true}
  - {sweep: push_left_mid, lo: 0, hi: 3, falls: 0, met: true}
  - {sweep: push_forward, lo: 0, hi: 3, falls: 0, met: true}
  - {sweep: push_backward, lo: 0, hi: 3, falls: 0, met: true}
aim_met: false
