task: imitation
config: /work/main/config/adaptation/sac_adaptation.yaml
reward: 1*r_h
command: /work/study_bin/train_sac /work/main/config/adaptation/sac_adaptation.yaml --env-config /work/main/results/studies/adaptation/gravel-hand-s2/env.yaml --seed 2 --steps 300000 --out /work/main/results/studies/adaptation/gravel-hand-s2
commit: 3b5c494
seed: 2
samples: 300000
updates: 73750
wall_seconds_total: 1717.16700085
wall_seconds_this_sitting: 1717.16700085
machine: 2 cores, 23 GiB, AMD EPYC
resumed: false
final_eval_10_episodes: {mean_return: 92.521171351085016, std_return: 20.483057744993154, mean_length: 223.69999999999999}
