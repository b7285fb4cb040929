ipmd_pendulum_v1:
  command: catkin_ws/devel/lib/cassie_irl/ipmd_pendulum --steps 30000 --out docs/pendulum/ipmd_pendulum.yaml (run from a copy of that binary and its libraries, built at the commit below)
  commit: c7aaf4c+dirty
  machine: 2 cores, 23 GiB, AMD EPYC
  started: 2026-12-15T18:31:31Z
  written: 2026-12-15T18:38:12Z
  seed: 1
  ipmd_steps_per_setting: 30000
  expert_sac_steps: 12000
  expert_return: -107.46425871804306
  random_return: -973.68457162515131
  demonstration_transitions: 2000
  evaluation: true return of the same 10 episodes (a pendulum seeded 99); irl_return = mean of the last three evaluations; progress = (irl - random) / (expert - random)
  settings:
    - name: average, lr 3e-5, reward every 10
      criterion: average reward
      lr_reward: 3.0000000000000001e-05
      state_only: false
      reward_every: 10
      irl_return: -92.614486863331337
      progress: 1.0171431812824554
      pearson_visited: 0.91001705670034549
      pearson_box: 0.67777618597840994
      wall_seconds: 104.737026908
      evaluations: [[3000, -1059.765062729191], [6000, -1536.0916527090253], [9000, -1235.5706350327728], [12000, -798.4904962610683], [15000, -255.45069299267911], [18000, -110.09075223365366], [21000, -94.137758036154565], [24000, -93.095360024112011], [27000, -92.428597871118455], [30000, -92.319502694763528]]
    - name: discounted 0.99, lr 3e-5, every 10
      criterion: discounted 0.99
      lr_reward: 3.0000000000000001e-05
      state_only: false
      reward_every: 10
      irl_return: -93.20341944985914
      progress: 1.0164632935243962
      pearson_visited: 0.93416565619614012
      pearson_box: 0.69310320029362249
      wall_seconds: 94.153184918999997
      evaluations: [[3000, -1053.3843081052476], [6000, -1539.1305382756555], [9000, -1195.0061354206703], [12000, -752.22318334496777], [15000, -258.22738325457834], [18000, -110.67418430124496], [21000, -94.877410343815427], [24000, -93.979597033625012], [27000, -93.152460489533468], [30000, -92.478200826418941]]
    - name: average, lr 3e-4, reward every 10
      criterion: average reward
      lr_reward: 0.00029999999999999997
      state_only: false
      reward_every: 10
      irl_return: -1159.950740197497
      progress: -0.21503324939035517
      pearson_visited: 0.92728913534598145
      pearson_box: 0.78042620808353647
      wall_seconds: 68.603645728000004
      evaluations: [[3000, -1643.5605438500475], [6000, -1338.3608455316466], [9000, -1563.8176911890992], [12000, -746.1674366525591], [15000, -773.76037621536341], [18000, -897.43119409181531], [21000, -1130.5218438207389], [24000, -1166.1737384931046], [27000, -1134.8229939244252], [30000, -1178.8554881749615]]
    - name: average, state-only, lr 3e-5, every 10
      criterion: average reward
      lr_reward: 3.0000000000000001e-05
      state_only: true
      reward_every: 10
      irl_return: -454.13082135987958
      progress: 0.59979400450862852
      pearson_visited: 0.94960081080069869
      pearson_box: 0.75981860920633548
      wall_seconds: 47.516349593999998
      evaluations: [[3000, -1082.1900834670603], [6000, -1334.556147977029], [9000, -1115.6728800287087], [12000, -581.42918121343996], [15000, -112.0581073535644], [18000, -92.842820274353414], [21000, -93.203447727839404], [24000, -1174.7984134838966], [27000, -94.204379635792847], [30000, -93.389670959949228]]
    - name: average, lr 3e-5, reward every update
      criterion: average reward
      lr_reward: 3.0000000000000001e-05
      state_only: false
      reward_every: 1
      irl_return: -1168.8712299587514
      progress: -0.22533142599546907
      pearson_visited: 0.93428808207891123
      pearson_box: 0.80879283863077867
      wall_seconds: 53.928363689000001
      evaluations: [[3000, -1629.2784863334905], [6000, -1183.8807706521009], [9000, -1329.8848094533319], [12000, -785.05827067998371], [15000, -698.68502840192627], [18000, -704.13180890218905], [21000, -730.61849732231826], [24000, -1043.5553551214603], [27000, -1237.6869643388691], [30000, -1225.3713704159254]]
    - name: discounted, lr 3e-5, every update
      criterion: discounted 0.99
      lr_reward: 3.0000000000000001e-05
      state_only: false
      reward_every: 1
      irl_return: -919.56665476139779
      progress: 0.06247592680218874
      pearson_visited: 0.95320383482064353
      pearson_box: 0.7913016081122658
      wall_seconds: 24.901201078
      evaluations: [[3000, -1635.7887765936982], [6000, -772.19010029561059], [9000, -1472.9813688144327], [12000, -981.32678341129429], [15000, -1135.9041397810727], [18000, -1065.1273471784639], [21000, -945.07589602599842], [24000, -924.26058711012979], [27000, -915.60967127460935], [30000, -918.82970589945421]]
