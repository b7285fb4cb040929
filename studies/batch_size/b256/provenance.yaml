task: imitation
config: studies/batch_size/sac_imitation_b256.yaml
reward: 1*r_I
command: catkin_ws/devel/lib/cassie_irl/train_sac studies/batch_size/sac_imitation_b256.yaml --steps 220000
commit: 961a47a+dirty
seed: 0
samples: 220000
updates: 53750
wall_seconds_total: 1173.4265432029999
wall_seconds_this_sitting: 102.461693716
machine: 2 cores, 23 GiB, AMD EPYC
resumed: true
final_eval_10_episodes: {mean_return: 289.20553618362635, std_return: 3.0889319926013923, mean_length: 400}
