task: imitation
config: /work/main/results/pipeline/small/expert/configs/train.yaml
reward: 1*r_I
command: /work/pipe_bin/train_sac /work/main/results/pipeline/small/expert/configs/train.yaml --steps 250000 --out /work/main/results/pipeline/small/expert/s2 --env-config /work/main/results/pipeline/small/gait/imitation.yaml --seed 2
commit: 9183edc+dirty
seed: 2
samples: 250000
updates: 61052
wall_seconds_total: 1257.032800793
wall_seconds_this_sitting: 1257.032800793
machine: 2 cores, 23 GiB, AMD EPYC
resumed: false
final_eval_10_episodes: {mean_return: 267.76270854442504, std_return: 3.1578299606037761, mean_length: 400}
