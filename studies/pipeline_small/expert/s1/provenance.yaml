task: imitation
config: /work/main/results/pipeline/small/expert/configs/train.yaml
reward: 1*r_I
command: /work/pipe_bin/train_sac /work/main/results/pipeline/small/expert/configs/train.yaml --steps 250000 --out /work/main/results/pipeline/small/expert/s1 --env-config /work/main/results/pipeline/small/gait/imitation.yaml --seed 1
commit: 9183edc
seed: 1
samples: 250000
updates: 61051
wall_seconds_total: 1058.371299726
wall_seconds_this_sitting: 1058.371299726
machine: 2 cores, 23 GiB, AMD EPYC
resumed: false
final_eval_10_episodes: {mean_return: 273.52327601756468, std_return: 2.4796244155774234, mean_length: 400}
