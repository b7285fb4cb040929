# train_ipmd of the pipeline's ipmd stage
# derived from config/ipmd_cassie.yaml by scripts/reproduce.py
env_config: results/pipeline/small/gait/imitation.yaml
num_envs: 4
env_threads: 1
sac:
  hidden:
  - 256
  - 256
  batch: 512
  gamma: 0.99
  tau: 0.005
  lr_policy: 0.0003
  lr_critic: 0.0003
  lr_alpha: 0.0003
  init_alpha: 0.2
  torch_threads: 1
  seed: 1
ipmd:
  reward_hidden:
  - 256
  - 256
  state_only: false
  lr_reward: 3.0e-05
  reward_l2: 0.05
  reward_penalty: square
  average_reward: true
  rho: batch_mean
  mirror_eta: 0.0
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
