task: imitation
config: /work/main/results/pipeline/small/expert/configs/train.yaml
reward: 1*r_I
command: /work/pipe_bin/train_sac /work/main/results/pipeline/small/expert/configs/train.yaml --steps 250000 --out /work/main/results/pipeline/small/expert/s0 --env-config /work/main/results/pipeline/small/gait/imitation.yaml --seed 0
commit: 57de6f8+dirty
seed: 0
samples: 250000
updates: 61250
wall_seconds_total: 922.28680650499996
wall_seconds_this_sitting: 922.28680650499996
machine: 2 cores, 23 GiB, AMD EPYC
resumed: false
final_eval_10_episodes: {mean_return: 290.91484218895681, std_return: 3.8678607139435832, mean_length: 400}
