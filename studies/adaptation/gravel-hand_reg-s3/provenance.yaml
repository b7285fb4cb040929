task: imitation
config: /work/main/config/adaptation/sac_adaptation.yaml
reward: 1*r_h + 1*r_v(paper)
command: /work/study_bin/train_sac /work/main/config/adaptation/sac_adaptation.yaml --env-config /work/main/results/studies/adaptation/gravel-hand_reg-s3/env.yaml --seed 3 --steps 300000 --out /work/main/results/studies/adaptation/gravel-hand_reg-s3 --no-resume
commit: 32295af+dirty
seed: 3
samples: 300000
updates: 73750
wall_seconds_total: 3735.5188713809998
wall_seconds_this_sitting: 3735.5188713809998
machine: 2 cores, 23 GiB, AMD EPYC
resumed: false
final_eval_10_episodes: {mean_return: 1426.3769643679955, std_return: 395.78733311046057, mean_length: 519.79999999999995}
