# train_sac of the pipeline's adaptation stage
# derived from config/adaptation/sac_adaptation.yaml by scripts/reproduce.py
env: imitation
env_config: results/pipeline/small/adaptation/base.yaml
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
  seed: 1
learner:
  total_steps: 200000
  start_steps: 10000
  update_after: 5000
  updates_per_step: 0.25
  replay_capacity: 1000000
  eval_every: 20000
  eval_episodes: 3
  checkpoint_every: 20000
  log_every: 4000
  concurrent: true
  max_lag: 200
  out_dir: results/adaptation
  seed: 1
