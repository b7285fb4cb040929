# The shipped stage-two artefacts: the IRL policy (config/policies/irl_policy_mlp.yaml) and the
# learned reward r_theta (config/rewards/reward_mlp.yaml), from the same IPMD run.
artefacts:
  policy: config/policies/irl_policy_mlp.yaml   # cassie_irl_mlp_v1, deterministic tanh(mean), 69 -> 256 -> 256 -> 10, version 9
  reward: config/rewards/reward_mlp.yaml        # cassie_irl_mlp_v1 kind reward, input state_action, 79 -> 256 -> 256 -> 1, version 9
task: IPMD (average reward, SAC-style policy step eta = 0, reward step every 10 updates) on the imitation MDP, flat ground
config: config/ipmd_cassie.yaml                 # reward lr 3e-5, lambda 0.05 with reward_penalty square, reward 256x256; agent as the expert's
demonstrations: 4010 transitions, 10 episodes of 400 steps of the shipped expert recorded in the lockstep graph (launch/demonstrations.launch), read with read_demonstrations --out
command: ./catkin_ws/devel/lib/cassie_irl/train_ipmd config/ipmd_cassie.yaml --demos results/demos/expert_transitions.bin
commit: 990571d    # built from the working tree just before this commit (reward_penalty), which committed it unchanged
seed: 1
samples: 440468    # stopped with Ctrl-C (a checkpoint); 1e6 budgeted
updates: 108744
reward_steps: 10874
wall_seconds: 2615 # 44 min, 2 vCPUs; the machine also built and tested code meanwhile
machine: 2 vCPUs (AMD EPYC), 23 GiB, Debian 12 (the development VM)
learning_curve: docs/figures/irl_learning_curve.png (from config/policies/irl_metrics.csv; the curve is the true r_I, which the agent never sees)
evaluation:   # ./catkin_ws/devel/lib/cassie_irl/eval_imitation config/policies/irl_policy_mlp.yaml (the expert's 10 episodes, seed 20000); config/policies/irl_eval.yaml
  falls: 0
  mean_length: 400
  mean_episodic_r_I: 282.5   # expert 285.7 on the same episodes: 0.989x (issue: >= 0.9x, aim >= 1.0x)
  mean_step_r_I: 0.706
  forward_speed: 0.754       # m/s; reference 0.790, expert 0.738
  in_the_graph: 3 episodes of 400 steps without a fall (launch/demonstrations.launch with this policy)
reward_ranking:   # ./catkin_ws/devel/lib/cassie_irl/rank_reward config/rewards/reward_mlp.yaml config/policies/expert_mlp.yaml; config/rewards/reward_rank.yaml
  expert: 16.62    # mean r_theta per transition (10 episodes of 400 steps)
  random: -20.56   # uniform actions, 34.5 steps per episode
  falling: -18.54  # delta-a = 0, 35.3 steps per episode
