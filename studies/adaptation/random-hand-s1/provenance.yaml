task: imitation
config: /work/main/config/adaptation/sac_adaptation.yaml
reward: 1*r_h
command: /work/study_bin/train_sac /work/main/config/adaptation/sac_adaptation.yaml --env-config /work/main/results/studies/adaptation/random-hand-s1/env.yaml --seed 1 --steps 300000 --out /work/main/results/studies/adaptation/random-hand-s1 --no-resume
commit: 5269e9e
seed: 1
samples: 300000
updates: 73625
wall_seconds_total: 6105.929660586
wall_seconds_this_sitting: 6105.929660586
machine: 2 cores, 23 GiB, AMD EPYC
resumed: false
final_eval_10_episodes: {mean_return: 39.408149791889677, std_return: 4.4681264895444812, mean_length: 93}
