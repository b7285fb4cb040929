task: imitation
config: /work/main/config/adaptation/sac_adaptation.yaml
reward: 1*r_h + 0.02*r_theta(config/rewards/reward_mlp.yaml)
command: /work/study_bin/train_sac /work/main/config/adaptation/sac_adaptation.yaml --env-config /work/main/results/studies/adaptation/gravel-hand_learned-s2/env.yaml --seed 2 --steps 300000 --out /work/main/results/studies/adaptation/gravel-hand_learned-s2
commit: 8a373e4
seed: 2
samples: 300000
updates: 73750
wall_seconds_total: 1014.674721176
wall_seconds_this_sitting: 1014.674721176
machine: 2 cores, 23 GiB, AMD EPYC
resumed: false
final_eval_10_episodes: {mean_return: 51.834932474724383, std_return: 19.642054539703722, mean_length: 147.09999999999999}
