task: imitation
config: /work/main/config/adaptation/sac_adaptation.yaml
reward: 1*r_h + 0.02*r_theta(config/rewards/reward_mlp.yaml)
command: /work/study_bin/train_sac /work/main/config/adaptation/sac_adaptation.yaml --env-config /work/main/results/studies/adaptation/gravel-hand_learned-s1/env.yaml --seed 1 --steps 300000 --out /work/main/results/studies/adaptation/gravel-hand_learned-s1
commit: e623929+dirty
seed: 1
samples: 300000
updates: 73750
wall_seconds_total: 1202.2550398799999
wall_seconds_this_sitting: 1202.2550398799999
machine: 2 cores, 23 GiB, AMD EPYC
resumed: false
final_eval_10_episodes: {mean_return: 58.509048434842818, std_return: 27.426450283228689, mean_length: 208.30000000000001}
