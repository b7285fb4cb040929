task: imitation
config: /work/main/config/adaptation/sac_adaptation.yaml
reward: 1*r_h + 1*r_v(paper)
command: /work/study_bin/train_sac /work/main/config/adaptation/sac_adaptation.yaml --env-config /work/main/results/studies/adaptation/gravel-hand_reg-s1/env.yaml --seed 1 --steps 300000 --out /work/main/results/studies/adaptation/gravel-hand_reg-s1
commit: 6437a32+dirty
seed: 1
samples: 300000
updates: 73750
wall_seconds_total: 2582.1674485369999
wall_seconds_this_sitting: 2582.1674485369999
machine: 2 cores, 23 GiB, AMD EPYC
resumed: false
final_eval_10_episodes: {mean_return: 1284.1652836664462, std_return: 501.54760294835148, mean_length: 459.89999999999998}
