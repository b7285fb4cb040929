task: imitation
config: studies/batch_size/sac_imitation_b512.yaml
reward: 1*r_I
command: catkin_ws/devel/lib/cassie_irl/train_sac studies/batch_size/sac_imitation_b512.yaml --steps 200000
commit: 961a47a+dirty
seed: 0
samples: 200000
updates: 48750
wall_seconds_total: 1578.8428505890001
wall_seconds_this_sitting: 0.0043971160000000004
machine: 2 cores, 23 GiB, AMD EPYC
resumed: true
final_eval_10_episodes: {mean_return: 275.07327517485544, std_return: 1.6409387585687016, mean_length: 400}
