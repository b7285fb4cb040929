stage: "two: IPMD on the imitation MDP from expert demonstrations"
config: /work/main/results/pipeline/small/ipmd/configs/s1.yaml
command: /work/pipe_bin/train_ipmd /work/main/results/pipeline/small/ipmd/configs/s1.yaml --steps 200000 --out /work/main/results/pipeline/small/ipmd/s1 --demos /work/main/results/pipeline/small/demos/expert_transitions.bin
commit: 92ff395+dirty
seed: 1
demonstration_transitions: 3991
samples: 200000
updates: 48641
reward_steps: 4864
weights_version: 4
wall_seconds_total: 974.17303368700004
machine: 2 cores, 23 GiB, AMD EPYC
final_eval_10_episodes_true_r_I: {mean_return: 68.513958109510185, std_return: 24.987842174997535, mean_length: 103.90000000000001}
