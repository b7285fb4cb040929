# train_sac of the pipeline's expert stage
# derived from config/sac_imitation.yaml by scripts/reproduce.py
env: imitation
env_config: results/pipeline/small/gait/imitation.yaml
num_envs: 4
env_threads: 1
sac:
  hidden:
  - 256
  - 256
  batch: 256
  gamma: 0.99
  tau: 0.005
  lr_policy: 0.0003
  lr_critic: 0.0003
  lr_alpha: 0.0003
  init_alpha: 0.2
  torch_threads: 1
  seed: 0
learner:
  total_steps: 3000000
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
  out_dir: results/expert
  seed: 0
