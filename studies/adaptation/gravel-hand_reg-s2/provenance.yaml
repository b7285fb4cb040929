task: imitation
config: /work/main/config/adaptation/sac_adaptation.yaml
reward: 1*r_h + 1*r_v(paper)
command: /work/study_bin/train_sac /work/main/config/adaptation/sac_adaptation.yaml --env-config /work/main/results/studies/adaptation/gravel-hand_reg-s2/env.yaml --seed 2 --steps 300000 --out /work/main/results/studies/adaptation/gravel-hand_reg-s2
commit: d52362f+dirty
seed: 2
samples: 300000
updates: 73650
wall_seconds_total: 2102.6656250329997
wall_seconds_this_sitting: 2020.7847715549999
machine: 2 cores, 23 GiB, AMD EPYC
resumed: true
final_eval_10_episodes: {mean_return: 1102.7857308192133, std_return: 416.61411989580785, mean_length: 407.80000000000001}
