task: imitation
config: /work/main/config/adaptation/sac_adaptation.yaml
reward: 1*r_h + 0.02*r_theta(config/rewards/reward_mlp.yaml) + 1*r_v(paper)
command: /work/study_bin/train_sac /work/main/config/adaptation/sac_adaptation.yaml --env-config /work/main/results/studies/adaptation/gravel-hand_learned_reg-s2/env.yaml --seed 2 --steps 300000 --out /work/main/results/studies/adaptation/gravel-hand_learned_reg-s2
commit: 97926dc+dirty
seed: 2
samples: 300000
updates: 73666
wall_seconds_total: 1256.8767725979999
wall_seconds_this_sitting: 289.08515007199998
machine: 2 cores, 23 GiB, AMD EPYC
resumed: true
final_eval_10_episodes: {mean_return: 1211.0946663558746, std_return: 377.22444931366755, mean_length: 515.5}
