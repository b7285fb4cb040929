task: imitation
config: /work/main/results/pipeline/small/adaptation/sac_adaptation.yaml
reward: 1*r_h + 0.02*r_theta(results/pipeline/small/ipmd/s0/reward_mlp.yaml)
command: /work/pipe_bin/train_sac /work/main/results/pipeline/small/adaptation/sac_adaptation.yaml --env-config /work/main/results/pipeline/small/adaptation/work/gravel-hand_learned-s1/env.yaml --seed 1 --steps 150000 --out /work/main/results/pipeline/small/adaptation/work/gravel-hand_learned-s1 --no-resume
commit: 915548b
seed: 1
samples: 150000
updates: 36249
wall_seconds_total: 370.93958950699999
wall_seconds_this_sitting: 370.93958950699999
machine: 2 cores, 23 GiB, AMD EPYC
resumed: false
final_eval_10_episodes: {mean_return: 27.545756988425335, std_return: 7.3234283191408949, mean_length: 85}
