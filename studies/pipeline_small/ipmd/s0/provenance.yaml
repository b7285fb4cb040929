stage: "two: IPMD on the imitation MDP from expert demonstrations"
config: /work/main/results/pipeline/small/ipmd/configs/s0.yaml
command: /work/pipe_bin/train_ipmd /work/main/results/pipeline/small/ipmd/configs/s0.yaml --steps 200000 --out /work/main/results/pipeline/small/ipmd/s0 --demos /work/main/results/pipeline/small/demos/expert_transitions.bin
commit: c40cd7c+dirty
seed: 0
demonstration_transitions: 3991
samples: 200000
updates: 48536
reward_steps: 4853
weights_version: 5
wall_seconds_total: 1550.4044952290001
machine: 2 cores, 23 GiB, AMD EPYC
final_eval_10_episodes_true_r_I: {mean_return: 111.26249488152682, std_return: 40.773801374883334, mean_length: 164.30000000000001}
