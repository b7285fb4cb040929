task: imitation
config: /work/main/config/adaptation/sac_adaptation.yaml
reward: 1*r_h + 0.02*r_theta(config/rewards/reward_mlp.yaml) + 1*r_v(paper)
command: /work/study_bin/train_sac /work/main/config/adaptation/sac_adaptation.yaml --env-config /work/main/results/studies/adaptation/gravel-hand_learned_reg-s3/env.yaml --seed 3 --steps 300000 --out /work/main/results/studies/adaptation/gravel-hand_learned_reg-s3
commit: fa6f778+dirty
seed: 3
samples: 300000
updates: 73720
wall_seconds_total: 9958.9162432020003
wall_seconds_this_sitting: 879.89703337499998
machine: 2 cores, 23 GiB, AMD EPYC
resumed: true
final_eval_10_episodes: {mean_return: 892.60923927685474, std_return: 451.76319887985517, mean_length: 380.69999999999999}
