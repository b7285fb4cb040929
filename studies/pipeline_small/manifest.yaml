# scripts/reproduce.py's manifest of this run, its paths relative to this folder (scripts/ship_pipeline.py)
pipeline:
  preset: small
  commit: 915548b
  dirty: false
  machine: 2 CPUs, AMD EPYC, 24 GiB
  started: '2026-12-15T16:57:35+00:00'
  out: .
  preset_file: config/pipeline/small.yaml
  seeds:
  - 0
  - 1
  - 2
  written: '2026-12-15T17:11:33+00:00'
  shipped_from: results/pipeline/small
stages:
  gait:
    wall_seconds: 0.094
    trajectory: gait/walk.traj
    env_config: gait/imitation.yaml
  expert:
    wall_seconds: 3286.756
    samples: 250000
    samples_total: 750000
    seeds:
      '0':
        policy: expert/s0/policy_mlp.yaml
        metrics: expert/s0/metrics.csv
        eval: expert_eval/s0.yaml
        run_dir: expert/s0
        provenance: expert/s0/provenance.yaml
        samples: 250000
        train_wall_seconds: 922.286806505
        meets_bar: true
      '1':
        policy: expert/s1/policy_mlp.yaml
        metrics: expert/s1/metrics.csv
        eval: expert_eval/s1.yaml
        run_dir: expert/s1
        provenance: expert/s1/provenance.yaml
        samples: 250000
        train_wall_seconds: 1058.371299726
        meets_bar: true
      '2':
        policy: expert/s2/policy_mlp.yaml
        metrics: expert/s2/metrics.csv
        eval: expert_eval/s2.yaml
        run_dir: expert/s2
        provenance: expert/s2/provenance.yaml
        samples: 250000
        train_wall_seconds: 1257.032800793
        meets_bar: false
  expert_eval:
    wall_seconds: 43.555
    episodes: 10
    seeds:
      '0':
        eval: expert_eval/s0.yaml
        meets_bar: true
        falls: 0
        mean_step_reward: 0.7236530463973596
        mean_episodic_return: 289.46121855894376
        forward_speed: 0.7719703469291846
      '1':
        eval: expert_eval/s1.yaml
        meets_bar: true
        falls: 0
        mean_step_reward: 0.680046926167224
        mean_episodic_return: 272.01877046688946
        forward_speed: 0.8080392445115315
      '2':
        eval: expert_eval/s2.yaml
        meets_bar: false
        falls: 0
        mean_step_reward: 0.66552379200962
        mean_episodic_return: 266.209516803848
        forward_speed: 0.8315353155453934
    bar_met: 2
    bar_missed: 1
  demos:
    wall_seconds: 27.931
    expert_seed: 0
    policy: expert/s0/policy_mlp.yaml
    bag: demos/expert.bag
    transitions: demos/expert_transitions.bin
    episodes: 10
    episode_steps: 400
    transitions_count: 3991
    episodes_read: 10
    falls: 0
  ipmd:
    wall_seconds: 2391.938
    samples: 200000
    samples_total: 600000
    seeds:
      '0':
        policy: ipmd/s0/policy_mlp.yaml
        reward: ipmd/s0/reward_mlp.yaml
        metrics: ipmd/s0/metrics.csv
        eval: irl_eval/s0.yaml
        run_dir: ipmd/s0
        provenance: ipmd/s0/provenance.yaml
        samples: 200000
        train_wall_seconds: 1550.404495229
        meets_bar: false
      '1':
        policy: ipmd/s1/policy_mlp.yaml
        reward: ipmd/s1/reward_mlp.yaml
        metrics: ipmd/s1/metrics.csv
        eval: irl_eval/s1.yaml
        run_dir: ipmd/s1
        provenance: ipmd/s1/provenance.yaml
        samples: 200000
        train_wall_seconds: 974.173033687
        meets_bar: false
      '2':
        policy: ipmd/s2/policy_mlp.yaml
        reward: ipmd/s2/reward_mlp.yaml
        metrics: ipmd/s2/metrics.csv
        eval: irl_eval/s2.yaml
        run_dir: ipmd/s2
        provenance: ipmd/s2/provenance.yaml
        samples: 200000
        train_wall_seconds: 1007.491080108
        meets_bar: false
  irl_eval:
    wall_seconds: 15.647
    episodes: 10
    expert_seed: 0
    expert_eval: irl_eval/expert.yaml
    ratio:
      per_seed:
        '0': 0.46699386822072064
        '1': 0.19807008166911827
        '2': 0.21041054070304757
      mean: 0.29182483019762884
      ci95: 0.37718779852895906
    ratio_file: irl_eval/ratio.yaml
    seeds:
      '0':
        eval: irl_eval/s0.yaml
        meets_bar: false
        mean_episodic_return: 135.1766141547246
        mean_step_reward: 0.6780393794350992
      '1':
        eval: irl_eval/s1.yaml
        meets_bar: false
        mean_episodic_return: 57.33360720001248
        mean_step_reward: 0.66240816722796
      '2':
        eval: irl_eval/s2.yaml
        meets_bar: false
        mean_episodic_return: 60.90569150955039
        mean_step_reward: 0.6716289169861946
  irl_bags:
    wall_seconds: 23.914
    episodes: 3
    episode_steps: 400
    seeds:
      '0':
        bag: irl_bags/s0.bag
      '1':
        bag: irl_bags/s1.bag
      '2':
        bag: irl_bags/s2.bag
  analysis:
    wall_seconds: 28.641
    seeds:
      '0':
        dir: analysis/s0
        ranking: analysis/s0/ranking.csv
        summary: analysis/s0/summary.yaml
        bag: irl_bags/s0.bag
      '1':
        dir: analysis/s1
        ranking: analysis/s1/ranking.csv
        summary: analysis/s1/summary.yaml
        bag: irl_bags/s1.bag
      '2':
        dir: analysis/s2
        ranking: analysis/s2/ranking.csv
        summary: analysis/s2/summary.yaml
        bag: irl_bags/s2.bag
    rank_correlation: analysis/rank_correlation.yaml
    rank_correlation_mean:
      dimension: 0.6041721563460692
      group: 0.9277389277389277
  adaptation:
    wall_seconds: 828.642
    dir: adaptation
    study: adaptation/study.yaml
    reward_seed: 0
    samples: 150000
    runs:
    - name: gravel-hand-s1
      terrain: gravel
      reward: hand
      seed: 1
      samples: 150000
      dir: adaptation/artefacts/gravel-hand-s1
      policy: adaptation/artefacts/gravel-hand-s1/policy_mlp.yaml
      metrics: adaptation/artefacts/gravel-hand-s1/metrics.csv
      evaluation: adaptation/artefacts/gravel-hand-s1/evaluation.yaml
      falls: 10
      mean_speed: 0.10819648383524508
      mean_speed_ci95: 0.0387410514385973
    - name: gravel-hand_learned-s1
      terrain: gravel
      reward: hand_learned
      seed: 1
      samples: 150000
      dir: adaptation/artefacts/gravel-hand_learned-s1
      policy: adaptation/artefacts/gravel-hand_learned-s1/policy_mlp.yaml
      metrics: adaptation/artefacts/gravel-hand_learned-s1/metrics.csv
      evaluation: adaptation/artefacts/gravel-hand_learned-s1/evaluation.yaml
      falls: 10
      mean_speed: 0.1526293418686077
      mean_speed_ci95: 0.025164199569619024
  report:
    wall_seconds: 6.212
    dir: report
states:
  gait: done
  expert: done
  expert_eval: done
  demos: done
  ipmd: done
  irl_eval: done
  irl_bags: done
  analysis: done
  adaptation: done
  report: done
