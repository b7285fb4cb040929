policy: config/policies/expert_dr_mlp.yaml
env: config/imitation.yaml
plan: config/robustness/sweep.yaml
episodes_per_level: 10
seed: 30000
commit: 0d70bbd
command: ./catkin_ws/devel/lib/cassie_irl/eval_robustness config/policies/expert_dr_mlp.yaml --out results/robustness/expert_dr --threads 1
machine: 2 cores, 23 GiB, AMD EPYC
threads: 1
wall_seconds: 854.18071034900004
sweeps:
  - name: mass
    parameter: mass_scale
    unit: x
    levels:
      - {level: 0.69999999999999996, falls: 9, episodes: 10, mean_length: 248.59999999999999, mean_step_r_i: 0.58427737275725888, speed: 0.96918874830057733, lateral_drift: 0.66631213780275}
      - {level: 0.84999999999999998, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.74181638660317706, speed: 0.7992622377589742, lateral_drift: 0.24554414202975766}
      - {level: 1, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78426570419181274, speed: 0.77321509620670859, lateral_drift: 0.14160682164707819}
      - {level: 1.1499999999999999, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.74312996131758191, speed: 0.74030642580102346, lateral_drift: 0.52519367086872604}
      - {level: 1.3, falls: 10, episodes: 10, mean_length: 214, mean_step_r_i: 0.62056238099423333, speed: 0.67376736316179564, lateral_drift: 1.7189001899162015}
    envelope: [0.84999999999999998, 1.1499999999999999]
  - name: payload
    parameter: payload_mass
    unit: kg
    with: payload_z 0.1 m
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78426570419181274, speed: 0.77321509620670859, lateral_drift: 0.14160682164707819}
      - {level: 2.5, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78963437608811682, speed: 0.77154969725320455, lateral_drift: 0.23152058186328445}
      - {level: 5, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.73468880008911164, speed: 0.75155899260890568, lateral_drift: 0.65811974610146806}
      - {level: 7.5, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.65189089336927353, speed: 0.65777978547456972, lateral_drift: 1.5469335205269414}
      - {level: 10, falls: 10, episodes: 10, mean_length: 193, mean_step_r_i: 0.62875971095286975, speed: 0.77448560922419107, lateral_drift: 1.1051723496067134}
    envelope: [0, 7.5]
  - name: friction
    parameter: friction
    unit: ""
    levels:
      - {level: 0.29999999999999999, falls: 2, episodes: 10, mean_length: 336.60000000000002, mean_step_r_i: 0.62739617766164812, speed: 0.58384013703024717, lateral_drift: 0.20855756257426097}
      - {level: 0.5, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.71058557759663477, speed: 0.70809137089057139, lateral_drift: 0.33353802672532756}
      - {level: 0.80000000000000004, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.76661134875558035, speed: 0.75676681224716269, lateral_drift: 0.11024899251721551}
      - {level: 1, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78426570419181274, speed: 0.77321509620670859, lateral_drift: 0.14160682164707819}
      - {level: 1.2, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.79223036333926844, speed: 0.78007111245724337, lateral_drift: 0.14066482697813895}
    envelope: [0.5, 1.2]
  - name: motor_strength
    parameter: motor_strength
    unit: x
    levels:
      - {level: 0.69999999999999996, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78368848430590021, speed: 0.7720227799591145, lateral_drift: 0.14327291337483231}
      - {level: 0.80000000000000004, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78360009995639124, speed: 0.77270143575842698, lateral_drift: 0.1460216820519758}
      - {level: 0.84999999999999998, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78363399905120601, speed: 0.7727881950933615, lateral_drift: 0.14583549741066062}
      - {level: 0.90000000000000002, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78396902964969573, speed: 0.77304848014112681, lateral_drift: 0.14418658834247369}
      - {level: 1, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78426570419181274, speed: 0.77321509620670859, lateral_drift: 0.14160682164707819}
    envelope: [0.69999999999999996, 1]
  - name: motor_delay
    parameter: motor_delay
    unit: ms
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7842241551128375, speed: 0.76951169886075532, lateral_drift: 0.039883427394165109}
      - {level: 3, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78426570419181274, speed: 0.77321509620670859, lateral_drift: 0.14160682164707819}
      - {level: 5, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78044514435825241, speed: 0.76816222306417148, lateral_drift: 0.095675379615200798}
      - {level: 7.5, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78406933509226084, speed: 0.7788636898746415, lateral_drift: 0.14257518842249045}
      - {level: 10, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.77592943233918743, speed: 0.78406037642656146, lateral_drift: 0.25864340369628297}
      - {level: 15, falls: 2, episodes: 10, mean_length: 373.19999999999999, mean_step_r_i: 0.64578098413967355, speed: 0.66435832032699194, lateral_drift: 0.66635286540936123}
    envelope: [0, 10]
  - name: observation_delay
    parameter: observation_delay
    unit: ms
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78426570419181274, speed: 0.77321509620670859, lateral_drift: 0.14160682164707819}
      - {level: 5, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78128695683561877, speed: 0.77762519857151324, lateral_drift: 0.20350995723485274}
      - {level: 10, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.77062615728957584, speed: 0.80540571533234218, lateral_drift: 0.3027536111110648}
      - {level: 15, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.74480805358423807, speed: 0.81568809112861074, lateral_drift: 0.39051230796438408}
      - {level: 20, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.74395138420957529, speed: 0.81710089098182181, lateral_drift: 0.099683123831096926}
    envelope: [0, 20]
  - name: pd_gains
    parameter: pd_gain_scale
    unit: x
    levels:
      - {level: 0.69999999999999996, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.71523272405319249, speed: 0.74699463969346758, lateral_drift: 0.27628370551134929}
      - {level: 0.84999999999999998, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.76381516660056914, speed: 0.76666007238134071, lateral_drift: 0.13473761522363153}
      - {level: 1, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78426570419181274, speed: 0.77321509620670859, lateral_drift: 0.14160682164707819}
      - {level: 1.1499999999999999, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.79388794919043926, speed: 0.77050532161565155, lateral_drift: 0.037436626213391208}
      - {level: 1.3, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78385867327045022, speed: 0.76244780985383476, lateral_drift: 0.051052413941919561}
    envelope: [0.69999999999999996, 1.3]
  - name: springs
    parameter: spring_stiffness
    unit: x
    levels:
      - {level: 0.5, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.72461218975883535, speed: 0.80122696365805335, lateral_drift: 0.46932112965668793}
      - {level: 0.75, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78984875588761516, speed: 0.77687520300150759, lateral_drift: 0.074584060234112334}
      - {level: 1, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78426570419181274, speed: 0.77321509620670859, lateral_drift: 0.14160682164707819}
      - {level: 1.25, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.75711622784163501, speed: 0.75409461250343346, lateral_drift: 0.26294028745333076}
      - {level: 1.5, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.73744440128738309, speed: 0.73901874340625751, lateral_drift: 0.34477004638670861}
    envelope: [0.5, 1.5]
  - name: encoder_noise
    parameter: encoder_noise
    unit: rad
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78426570419181274, speed: 0.77321509620670859, lateral_drift: 0.14160682164707819}
      - {level: 0.002, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7856006427565001, speed: 0.77320569954415541, lateral_drift: 0.12666761200806098}
      - {level: 0.0050000000000000001, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78633010082613197, speed: 0.77307398291283569, lateral_drift: 0.10340019290303255}
      - {level: 0.01, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78172359753714482, speed: 0.77026725300319376, lateral_drift: 0.10608871434467586}
      - {level: 0.02, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.74952404122727956, speed: 0.74992997690211094, lateral_drift: 0.23368924480106007}
    envelope: [0, 0.02]
  - name: encoder_velocity_noise
    parameter: encoder_velocity_noise
    unit: rad/s
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78426570419181274, speed: 0.77321509620670859, lateral_drift: 0.14160682164707819}
      - {level: 0.050000000000000003, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78623758466934368, speed: 0.77332403591212928, lateral_drift: 0.10725847462147027}
      - {level: 0.10000000000000001, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78303787514271539, speed: 0.77169650708817472, lateral_drift: 0.10193304701103811}
      - {level: 0.20000000000000001, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.76351846342515561, speed: 0.76187671321299089, lateral_drift: 0.20016955918271884}
      - {level: 0.5, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.66491028234328475, speed: 0.67515134594551329, lateral_drift: 0.75927157720423499}
    envelope: [0, 0.5]
  - name: encoder_bias
    parameter: encoder_bias
    unit: rad
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78426570419181274, speed: 0.77321509620670859, lateral_drift: 0.14160682164707819}
      - {level: 0.0050000000000000001, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.76322229630205041, speed: 0.7816044188457788, lateral_drift: 0.25312072886658105}
      - {level: 0.01, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.71121830695784571, speed: 0.75737451945437917, lateral_drift: 0.88099950686972872}
      - {level: 0.02, falls: 5, episodes: 10, mean_length: 318, mean_step_r_i: 0.65408200349463885, speed: 0.68549168225911172, lateral_drift: 1.4885378433053766}
      - {level: 0.040000000000000001, falls: 7, episodes: 10, mean_length: 223, mean_step_r_i: 0.63386183231879856, speed: 0.63528484470250512, lateral_drift: 1.2108347835840685}
    envelope: [0, 0.01]
  - name: imu_noise
    parameter: imu_noise
    unit: rad
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78426570419181274, speed: 0.77321509620670859, lateral_drift: 0.14160682164707819}
      - {level: 0.0050000000000000001, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78395662402997157, speed: 0.77204921632375567, lateral_drift: 0.087727211203541253}
      - {level: 0.01, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.76826932764623579, speed: 0.76282002582627551, lateral_drift: 0.14128172496727054}
      - {level: 0.02, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7133750189788719, speed: 0.71870227204184722, lateral_drift: 0.30200279806751257}
      - {level: 0.040000000000000001, falls: 4, episodes: 10, mean_length: 326.60000000000002, mean_step_r_i: 0.61888356163887703, speed: 0.54783542800099361, lateral_drift: 0.84901649542367963}
    envelope: [0, 0.02]
  - name: imu_bias
    parameter: imu_bias
    unit: rad
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78426570419181274, speed: 0.77321509620670859, lateral_drift: 0.14160682164707819}
      - {level: 0.01, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.71228857057880623, speed: 0.78676517447240946, lateral_drift: 0.65506447730170714}
      - {level: 0.02, falls: 3, episodes: 10, mean_length: 341.69999999999999, mean_step_r_i: 0.62693451943150846, speed: 0.71001014950203389, lateral_drift: 1.3840721176995952}
      - {level: 0.050000000000000003, falls: 8, episodes: 10, mean_length: 165.90000000000001, mean_step_r_i: 0.6231300025125841, speed: 0.68540337185388034, lateral_drift: 1.4294554785814915}
      - {level: 0.10000000000000001, falls: 10, episodes: 10, mean_length: 63.899999999999999, mean_step_r_i: 0.64880120410688724, speed: 0.89450866707834786, lateral_drift: 0.76752318284177212}
    envelope: [0, 0.01]
  - name: gyro_noise
    parameter: gyro_noise
    unit: rad/s
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78426570419181274, speed: 0.77321509620670859, lateral_drift: 0.14160682164707819}
      - {level: 0.02, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78577080685284262, speed: 0.77332501469491732, lateral_drift: 0.11983276087231443}
      - {level: 0.050000000000000003, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78619845071277983, speed: 0.77341913997301126, lateral_drift: 0.092947115102089181}
      - {level: 0.10000000000000001, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.77957905256630577, speed: 0.77006753606878586, lateral_drift: 0.12517885068056742}
      - {level: 0.20000000000000001, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7410386963981348, speed: 0.74432898712201612, lateral_drift: 0.31195422376944826}
    envelope: [0, 0.20000000000000001]
  - name: velocity_noise
    parameter: velocity_noise
    unit: m/s
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78426570419181274, speed: 0.77321509620670859, lateral_drift: 0.14160682164707819}
      - {level: 0.050000000000000003, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.75796619321622083, speed: 0.75092991506186502, lateral_drift: 0.15712670055299932}
      - {level: 0.10000000000000001, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.67798447033055997, speed: 0.67330922564868534, lateral_drift: 0.26378584649416736}
      - {level: 0.20000000000000001, falls: 10, episodes: 10, mean_length: 158, mean_step_r_i: 0.62943297907032303, speed: 0.3090280198971842, lateral_drift: 0.49921103241477038}
      - {level: 0.40000000000000002, falls: 10, episodes: 10, mean_length: 80.599999999999994, mean_step_r_i: 0.65852715827607988, speed: 0.19133296502038014, lateral_drift: 0.4434772612599146}
    envelope: [0, 0.10000000000000001]
  - name: velocity_bias
    parameter: velocity_bias
    unit: m/s
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78426570419181274, speed: 0.77321509620670859, lateral_drift: 0.14160682164707819}
      - {level: 0.050000000000000003, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.71073565111533976, speed: 0.79185548362178493, lateral_drift: 0.5538601928198007}
      - {level: 0.10000000000000001, falls: 2, episodes: 10, mean_length: 374.5, mean_step_r_i: 0.61868460963241978, speed: 0.75359784333746505, lateral_drift: 1.4357439864317505}
      - {level: 0.20000000000000001, falls: 6, episodes: 10, mean_length: 238.59999999999999, mean_step_r_i: 0.58748113232885379, speed: 0.67692097049314914, lateral_drift: 1.8404143760212395}
      - {level: 0.29999999999999999, falls: 8, episodes: 10, mean_length: 198.69999999999999, mean_step_r_i: 0.5695382421719144, speed: 0.78095166559329354, lateral_drift: 1.6738876048467912}
    envelope: [0, 0.050000000000000003]
  - name: push_left
    parameter: push_impulse
    unit: N s
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78426570419181274, speed: 0.77321509620670859, lateral_drift: 0.14160682164707819}
      - {level: 3, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.77586478512060453, speed: 0.76727577290950877, lateral_drift: 0.031662052466113887}
      - {level: 6, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7410681736125484, speed: 0.75341803176616085, lateral_drift: 0.14428682685324287}
      - {level: 9, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.69462771041466187, speed: 0.72523969482695239, lateral_drift: 0.2264367093629279}
      - {level: 12, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.67615176416785583, speed: 0.72003834932046828, lateral_drift: 0.46275069334656055}
    envelope: [0, 12]
  - name: push_left_mid
    parameter: push_impulse
    unit: N s
    with: push_phase 0.5 of the gait cycle
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78426570419181274, speed: 0.77321509620670859, lateral_drift: 0.14160682164707819}
      - {level: 3, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.76976317816248885, speed: 0.76446145364778617, lateral_drift: 0.031833946922171064}
      - {level: 6, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.73014269788239705, speed: 0.74817437063078962, lateral_drift: 0.16752866989667464}
      - {level: 9, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.66429688921608354, speed: 0.70754081367774191, lateral_drift: 0.5989705174236617}
      - {level: 12, falls: 10, episodes: 10, mean_length: 213.80000000000001, mean_step_r_i: 0.62522772610649269, speed: 0.46227371934760075, lateral_drift: 1.7438899978474069}
    envelope: [0, 9]
  - name: push_forward
    parameter: push_impulse
    unit: N s
    with: push_direction 0 deg
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78426570419181274, speed: 0.77321509620670859, lateral_drift: 0.14160682164707819}
      - {level: 3, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7950450491159472, speed: 0.77792579202960888, lateral_drift: 0.10451206516364628}
      - {level: 6, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.79522226422945652, speed: 0.78244458222530056, lateral_drift: 0.13296767292601488}
      - {level: 9, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7691932064325061, speed: 0.78346790396339983, lateral_drift: 0.27821826644654207}
      - {level: 12, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.72363265508118213, speed: 0.76699826515856562, lateral_drift: 0.45126955869432894}
    envelope: [0, 12]
  - name: push_backward
    parameter: push_impulse
    unit: N s
    with: push_direction 180 deg
    levels:
      - {level: 0, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78426570419181274, speed: 0.77321509620670859, lateral_drift: 0.14160682164707819}
      - {level: 3, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.77213970800906739, speed: 0.7678340338567835, lateral_drift: 0.14792252009424742}
      - {level: 6, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.75030075691633225, speed: 0.75695619584802776, lateral_drift: 0.13018760446994765}
      - {level: 9, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.70796527259104902, speed: 0.73322835120203023, lateral_drift: 0.10788120217445611}
      - {level: 12, falls: 10, episodes: 10, mean_length: 194.59999999999999, mean_step_r_i: 0.63087639973492826, speed: 0.33568465431700523, lateral_drift: 1.0462418531155493}
    envelope: [0, 9]
  - name: gravel
    terrain: gravel
    unit: m (height cap)
    levels:
      - {level: 0.02, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.788597784859291, speed: 0.78035387982185611, lateral_drift: 0.13229423244873925}
      - {level: 0.040000000000000001, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.78041916034053127, speed: 0.77373695132963449, lateral_drift: 0.11399594690953221}
      - {level: 0.059999999999999998, falls: 0, episodes: 10, mean_length: 400, mean_step_r_i: 0.7583351647741895, speed: 0.76019741054385803, lateral_drift: 0.17277548947494492}
      - {level: 0.080000000000000002, falls: 3, episodes: 10, mean_length: 368.19999999999999, mean_step_r_i: 0.74013655975114934, speed: 0.7701111436746263, lateral_drift: 0.16026651592575919}
      - {level: 0.10000000000000001, falls: 7, episodes: 10, mean_length: 269.30000000000001, mean_step_r_i: 0.72912900411315995, speed: 0.7819693562334924, lateral_drift: 0.40852087151245486}
    envelope: [0.02, 0.059999999999999998]
aim:
  - {sweep: mass, lo: 0.84999999999999998, hi: 1.1499999999999999, falls: 0, met: true}
  - {sweep: payload, lo: 0, hi: 5, falls: 0, met: true}
  - {sweep: friction, lo: 0.5, hi: 1.2, falls: 0, met: true}
  - {sweep: motor_strength, lo: 0.84999999999999998, hi: 1, falls: 0, met: true}
  - {sweep: motor_delay, lo: 0, hi: 10, falls: 0, met: true}
  - {sweep: observation_delay, lo: 0, hi: 10, falls: 0, met: true}
  - {sweep: push_left, lo: 0, hi: 3, falls: 0, met: true}
  - {sweep: push_left_mid, lo: 0, hi: 3, falls: 0, met: true}
  - {sweep: push_forward, lo: 0, hi: 3, falls: 0, met: true}
  - {sweep: push_backward, lo: 0, hi: 3, falls: 0, met: true}
aim_met: true
