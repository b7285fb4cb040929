task: imitation
config: /work/main/config/adaptation/sac_adaptation.yaml
reward: 1*r_h
command: /work/study_bin/train_sac /work/main/config/adaptation/sac_adaptation.yaml --env-config /work/main/results/studies/adaptation/random-hand-s2/env.yaml --seed 2 --steps 300000 --out /work/main/results/studies/adaptation/random-hand-s2 --no-resume
commit: 7b20e95
seed: 2
samples: 300000
updates: 73608
wall_seconds_total: 1863.058981484
wall_seconds_this_sitting: 1863.058981484
machine: 2 cores, 23 GiB, AMD EPYC
resumed: false
final_eval_10_episodes: {mean_return: 32.292318674436608, std_return: 3.5296053899601803, mean_length: 82.5}
