task: imitation
config: /work/main/config/adaptation/sac_adaptation.yaml
reward: 1*r_h + 0.02*r_theta(config/rewards/reward_mlp.yaml) + 1*r_v(paper)
command: /work/study_bin/train_sac /work/main/config/adaptation/sac_adaptation.yaml --env-config /work/main/results/studies/adaptation/gravel-hand_learned_reg-s1/env.yaml --seed 1 --steps 300000 --out /work/main/results/studies/adaptation/gravel-hand_learned_reg-s1 --no-resume
commit: 06a7870
seed: 1
samples: 300000
updates: 73750
wall_seconds_total: 2426.556627681
wall_seconds_this_sitting: 2426.556627681
machine: 2 cores, 23 GiB, AMD EPYC
resumed: false
final_eval_10_episodes: {mean_return: 1098.3036668430236, std_return: 396.90131600245712, mean_length: 459.19999999999999}
