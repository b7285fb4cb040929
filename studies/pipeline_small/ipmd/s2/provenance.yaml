stage: "two: IPMD on the imitation MDP from expert demonstrations"
config: /work/main/results/pipeline/small/ipmd/configs/s2.yaml
command: /work/pipe_bin/train_ipmd /work/main/results/pipeline/small/ipmd/configs/s2.yaml --steps 200000 --out /work/main/results/pipeline/small/ipmd/s2 --demos /work/main/results/pipeline/small/demos/expert_transitions.bin
commit: 92ff395+dirty
seed: 2
demonstration_transitions: 3991
samples: 200000
updates: 48611
reward_steps: 4861
weights_version: 4
wall_seconds_total: 1007.491080108
machine: 2 cores, 23 GiB, AMD EPYC
final_eval_10_episodes_true_r_I: {mean_return: 59.082965752567588, std_return: 18.874255969958707, mean_length: 87.400000000000006}
