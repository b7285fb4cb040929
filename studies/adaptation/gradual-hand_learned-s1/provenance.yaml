task: imitation
config: /work/main/config/adaptation/sac_adaptation.yaml
reward: 1*r_h + 0.02*r_theta(config/rewards/reward_mlp.yaml)
command: /work/study_bin/train_sac /work/main/config/adaptation/sac_adaptation.yaml --env-config /work/main/results/studies/adaptation/gradual-hand_learned-s1/env.yaml --seed 1 --steps 300000 --out /work/main/results/studies/adaptation/gradual-hand_learned-s1 --no-resume
commit: ca3ebe3+dirty
seed: 1
samples: 300000
updates: 73750
wall_seconds_total: 1089.042444812
wall_seconds_this_sitting: 1089.042444812
machine: 2 cores, 23 GiB, AMD EPYC
resumed: false
final_eval_10_episodes: {mean_return: 35.79175277043052, std_return: 12.768617848308345, mean_length: 106.40000000000001}
# note: trained in one sitting on 2026-12-15 from 23:06 UTC at nice 19, beside the hour's soak. The binary was
# /work/study_bin's, built from 31c851d; the commit above is the checkout when the run ended (its later commits
# touch the bag reader, the ROS subscribers, the fuzz harness and rostests, not train_sac)
