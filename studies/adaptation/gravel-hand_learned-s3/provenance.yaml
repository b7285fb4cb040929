task: imitation
config: /work/main/config/adaptation/sac_adaptation.yaml
reward: 1*r_h + 0.02*r_theta(config/rewards/reward_mlp.yaml)
command: /work/study_bin/train_sac /work/main/config/adaptation/sac_adaptation.yaml --env-config /work/main/results/studies/adaptation/gravel-hand_learned-s3/env.yaml --seed 3 --steps 300000 --out /work/main/results/studies/adaptation/gravel-hand_learned-s3
commit: 1b546de+dirty
seed: 3
samples: 300000
updates: 73641
wall_seconds_total: 3477.7882991440001
wall_seconds_this_sitting: 3477.7882991440001
machine: 2 cores, 23 GiB, AMD EPYC
resumed: false
final_eval_10_episodes: {mean_return: 65.976668834852916, std_return: 21.439517223563783, mean_length: 191.09999999999999}
