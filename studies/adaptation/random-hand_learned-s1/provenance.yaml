task: imitation
config: /work/main/config/adaptation/sac_adaptation.yaml
reward: 1*r_h + 0.02*r_theta(config/rewards/reward_mlp.yaml)
command: /work/study_bin/train_sac /work/main/config/adaptation/sac_adaptation.yaml --env-config /work/main/results/studies/adaptation/random-hand_learned-s1/env.yaml --seed 1 --steps 300000 --out /work/main/results/studies/adaptation/random-hand_learned-s1
commit: aa4abaa+dirty
seed: 1
samples: 300000
updates: 73750
wall_seconds_total: 3913.9816682310002
wall_seconds_this_sitting: 2018.4598439480001
machine: 2 cores, 23 GiB, AMD EPYC
resumed: true
final_eval_10_episodes: {mean_return: 26.94459324568216, std_return: 7.1185299257726875, mean_length: 82.299999999999997}
# note: wall_seconds_total (3914 s) includes two stops with this run SIGSTOPped: about 29 min on 2026-12-15,
# 13:53-14:22 UTC (a clean-clone suite), and 9 min, 18:21-18:30 UTC (benchmarks recorded); the rest of its second
# sitting ran at nice 19 beside builds and tests. The binary was /work/study_bin's (built before the
# SampleSource::valid change of session 9, which does not touch the in-process path); the commit above is the
# checkout when the run ended
