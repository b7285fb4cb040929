task: imitation
config: /work/main/config/adaptation/sac_adaptation.yaml
reward: 1*r_h
command: /work/study_bin/train_sac /work/main/config/adaptation/sac_adaptation.yaml --env-config /work/main/results/studies/adaptation/gravel-hand-s1/env.yaml --seed 1 --steps 300000 --out /work/main/results/studies/adaptation/gravel-hand-s1
commit: 42dce0b+dirty
seed: 1
samples: 300000
updates: 73750
wall_seconds_total: 2226.7976422380002
wall_seconds_this_sitting: 2226.7976422380002
machine: 2 cores, 23 GiB, AMD EPYC
resumed: false
final_eval_10_episodes: {mean_return: 93.325611273867167, std_return: 36.205237340441755, mean_length: 246.90000000000001}
