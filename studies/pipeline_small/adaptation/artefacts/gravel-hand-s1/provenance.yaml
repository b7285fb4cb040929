task: imitation
config: /work/main/results/pipeline/small/adaptation/sac_adaptation.yaml
reward: 1*r_h
command: /work/pipe_bin/train_sac /work/main/results/pipeline/small/adaptation/sac_adaptation.yaml --env-config /work/main/results/pipeline/small/adaptation/work/gravel-hand-s1/env.yaml --seed 1 --steps 150000 --out /work/main/results/pipeline/small/adaptation/work/gravel-hand-s1 --no-resume
commit: 915548b
seed: 1
samples: 150000
updates: 36249
wall_seconds_total: 433.99927518099997
wall_seconds_this_sitting: 433.99927518099997
machine: 2 cores, 23 GiB, AMD EPYC
resumed: false
final_eval_10_episodes: {mean_return: 37.941090046580698, std_return: 7.8367371328586026, mean_length: 97.599999999999994}
