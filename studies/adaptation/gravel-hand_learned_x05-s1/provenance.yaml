task: imitation
config: /work/main/config/adaptation/sac_adaptation.yaml
reward: 1*r_h + 0.05*r_theta(config/rewards/reward_mlp.yaml)
command: /work/study_bin/train_sac /work/main/config/adaptation/sac_adaptation.yaml --env-config /work/main/results/studies/adaptation/gravel-hand_learned_x05-s1/env.yaml --seed 1 --steps 300000 --out /work/main/results/studies/adaptation/gravel-hand_learned_x05-s1
commit: e1a2448+dirty
seed: 1
samples: 300000
updates: 73617
wall_seconds_total: 2200.0050997180001
wall_seconds_this_sitting: 2200.0050997180001
machine: 2 cores, 23 GiB, AMD EPYC
resumed: false
final_eval_10_episodes: {mean_return: 42.398198368958667, std_return: 12.056128296009184, mean_length: 115.59999999999999}
