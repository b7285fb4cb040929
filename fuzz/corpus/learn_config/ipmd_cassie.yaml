# Stage two on Cassie: IPMD (rl/ipmd.h) on the imitation MDP from the stage-1 expert's
# demonstrations (train_ipmd / the ipmd_trainer node; rl/imitation_irl.h). The agent's networks
# and budget follow the expert's (config/sac_imitation.yaml); the reward network is the paper's
# 256x256 MLP on (s, a).
env_config: config/imitation.yaml
num_envs: 4
env_threads: 1
sac:
  hidden: [256, 256]
  batch: 512
  gamma: 0.99                 # used only by the discounted comparison (ipmd.average_reward: false)
  tau: 0.005
  lr_policy: 3.0e-4
  lr_critic: 3.0e-4
  lr_alpha: 3.0e-4
  init_alpha: 0.2
  torch_threads: 1
  seed: 1
ipmd:
  reward_hidden: [256, 256]
  state_only: false
  lr_reward: 3.0e-5           # a tenth of the policy's: the pendulum study (README) shows 3e-4 stops the agent
  reward_l2: 0.05             # lambda
  reward_penalty: square      # lambda mean(r^2): bounds r_theta near 1/lambda = 20; rms let it grow without bound here (rl/ipmd.h)
  average_reward: true
  rho: batch_mean             # batch_mean | running
  mirror_eta: 0.0             # 0: the SAC-style policy step (rl/ipmd.h)
  mirror_period: 1000
  reward_every: 10
  reward_batch: 512
  seed: 1
learner:
  total_steps: 1000000
  start_steps: 10000
  update_after: 5000
  updates_per_step: 0.25
  replay_capacity: 1000000
  eval_every: 20000
  eval_episodes: 5
  checkpoint_every: 50000
  log_every: 4000
  concurrent: true
  max_lag: 200
  out_dir: results/ipmd_cassie
  seed: 1
