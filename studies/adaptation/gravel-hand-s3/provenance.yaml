task: imitation
config: /work/main/config/adaptation/sac_adaptation.yaml
reward: 1*r_h
command: /work/study_bin/train_sac /work/main/config/adaptation/sac_adaptation.yaml --env-config /work/main/results/studies/adaptation/gravel-hand-s3/env.yaml --seed 3 --steps 300000 --out /work/main/results/studies/adaptation/gravel-hand-s3
commit: 2802247+dirty
seed: 3
samples: 300000
updates: 73750
wall_seconds_total: 2228.7690729569999
wall_seconds_this_sitting: 2228.7690729569999
machine: 2 cores, 23 GiB, AMD EPYC
resumed: false
final_eval_10_episodes: {mean_return: 133.40606010179013, std_return: 51.24675812415061, mean_length: 336}
